#include "service/camera/frame_source.h"

#include <unistd.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include <gtest/gtest.h>

#include "service/base/config_error.h"
#include "service/camera/test_scene.h"

namespace gazed {
namespace {

TEST(TestSceneTest, IsAPureFunctionOfTimeThatMoves) {
  const TestScene scene(cv::Size(320, 240));
  const cv::Mat a = scene.Render(1.25), b = scene.Render(1.25), c = scene.Render(1.5);
  ASSERT_EQ(a.type(), CV_8UC3);
  ASSERT_EQ(a.size(), cv::Size(320, 240));
  EXPECT_EQ(cv::norm(a, b, cv::NORM_L1), 0);
  cv::Mat moved;
  cv::absdiff(a, c, moved);
  cv::cvtColor(moved, moved, cv::COLOR_RGB2GRAY);
  EXPECT_GT(cv::countNonZero(moved > 30), 500) << "objects should move in 0.25 s";
}

TEST(FrameSourceTest, TestSceneFramesAreSequencedAndStamped) {
  CameraOptions camera;
  camera.source = CameraSource::kTestScene;
  camera.rate_hz = 200;
  camera.width = 64;
  camera.height = 48;
  auto source = CreateFrameSource(camera);
  EXPECT_EQ(source->description(), "test_scene");
  std::stop_source stop;
  const auto first = source->Next(stop.get_token());
  const auto second = source->Next(stop.get_token());
  ASSERT_TRUE(first && second);
  EXPECT_EQ(first->sequence, 0u);
  EXPECT_EQ(second->sequence, 1u);
  EXPECT_GT(second->stamp_ns, first->stamp_ns);
  EXPECT_EQ(second->rgb.size(), cv::Size(64, 48));
  stop.request_stop();
  EXPECT_FALSE(source->Next(stop.get_token()).has_value());
}

std::string WriteVideo(int frames) {
  const std::string path = ::testing::TempDir() + "/gazed-source-" + std::to_string(getpid()) + ".avi";
  cv::VideoWriter writer(path, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30, cv::Size(80, 60));
  EXPECT_TRUE(writer.isOpened());
  for (int i = 0; i < frames; ++i) {
    cv::Mat bgr(60, 80, CV_8UC3, cv::Scalar(255, 0, 0));  // blue in BGR
    cv::putText(bgr, std::to_string(i), {5, 40}, cv::FONT_HERSHEY_SIMPLEX, 1, {0, 0, 255});
    writer.write(bgr);
  }
  return path;
}

TEST(FrameSourceTest, VideoFileFramesAreRgbAndEndOrLoop) {
  CameraOptions config;
  config.source = CameraSource::kVideo;
  config.video_path = WriteVideo(3);
  config.rate_hz = 500;
  config.loop = false;
  std::stop_source stop;
  {
    auto source = CreateFrameSource(config);
    EXPECT_EQ(source->description(), "video:" + config.video_path);
    EXPECT_EQ(source->size(), cv::Size(80, 60));
    int count = 0;
    while (auto frame = source->Next(stop.get_token())) {
      const cv::Vec3b pixel = frame->rgb.at<cv::Vec3b>(55, 75);
      EXPECT_GT(pixel[2], 200) << "blue must be in the third channel of RGB";
      EXPECT_LT(pixel[0], 60);
      ++count;
    }
    EXPECT_EQ(count, 3);
  }
  config.loop = true;
  auto looping = CreateFrameSource(config);
  for (int i = 0; i < 7; ++i) {
    const auto frame = looping->Next(stop.get_token());
    ASSERT_TRUE(frame.has_value()) << "a looping video never ends (frame " << i << ")";
    EXPECT_EQ(frame->sequence, static_cast<uint64_t>(i));
  }
}

TEST(FrameSourceTest, UnreadableVideoIsAClearError) {
  CameraOptions config;
  config.source = CameraSource::kVideo;
  config.video_path = "/nonexistent/clip.avi";
  try {
    CreateFrameSource(config);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& error) {
    EXPECT_STREQ(error.what(),
                 "camera.video_path: cannot open video '/nonexistent/clip.avi' (missing, "
                 "unreadable, or not a format OpenCV can decode)");
  }
}

}  // namespace
}  // namespace gazed
