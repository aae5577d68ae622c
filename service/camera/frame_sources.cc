// The frame sources that need no robot: the generated test scene and a video file.
#include <unistd.h>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "service/base/config_error.h"
#include "service/base/pacer.h"
#include "service/camera/frame_source.h"
#include "service/camera/test_scene.h"

namespace gazed {
namespace {

class TestSceneSource final : public FrameSource {
 public:
  TestSceneSource(cv::Size size, double rate_hz) : scene_(size), pacer_(rate_hz) {}

  std::optional<Frame> Next(const std::stop_token& stop) override {
    const auto stamp = pacer_.WaitNextTick(stop);
    if (!stamp) return std::nullopt;
    if (sequence_ == 0) start_ns_ = *stamp;
    return Frame{scene_.Render(static_cast<double>(*stamp - start_ns_) * 1e-9), *stamp,
                 sequence_++, std::nullopt};
  }

  std::string description() const override { return "test_scene"; }
  cv::Size size() const override { return scene_.size(); }

 private:
  TestScene scene_;
  Pacer pacer_;
  uint64_t sequence_ = 0;
  int64_t start_ns_ = 0;
};

class VideoFileSource final : public FrameSource {
 public:
  VideoFileSource(const std::string& path, bool loop, double rate_hz)
      : path_(path), loop_(loop), pacer_(rate_hz) {
    // FFmpeg only: OpenCV's other backends would take the path for a GStreamer pipeline or
    // an image-sequence pattern and fill the log with their complaints.
    if (access(path.c_str(), R_OK) != 0 || !capture_.open(path, cv::CAP_FFMPEG) ||
        !capture_.read(first_) || first_.empty()) {
      throw ConfigError("camera.video_path: cannot open video '" + path +
                        "' (missing, unreadable, or not a format OpenCV can decode)");
    }
    size_ = first_.size();
  }

  std::optional<Frame> Next(const std::stop_token& stop) override {
    const auto stamp = pacer_.WaitNextTick(stop);
    if (!stamp) return std::nullopt;
    cv::Mat bgr;
    if (!first_.empty()) {
      bgr = first_;
      first_.release();
    } else if (!capture_.read(bgr) || bgr.empty()) {
      if (!loop_ || !capture_.set(cv::CAP_PROP_POS_FRAMES, 0) || !capture_.read(bgr) ||
          bgr.empty()) {
        return std::nullopt;
      }
    }
    if (bgr.size() != size_) cv::resize(bgr, bgr, size_);  // keep every frame one size
    Frame frame{cv::Mat(), *stamp, sequence_++, std::nullopt};
    cv::cvtColor(bgr, frame.rgb, cv::COLOR_BGR2RGB);
    return frame;
  }

  std::string description() const override { return "video:" + path_; }
  cv::Size size() const override { return size_; }

 private:
  std::string path_;
  bool loop_;
  Pacer pacer_;
  cv::VideoCapture capture_;
  cv::Mat first_;  // read at open to learn the size; delivered as frame 0
  cv::Size size_;
  uint64_t sequence_ = 0;
};

}  // namespace

std::unique_ptr<FrameSource> CreateFrameSource(const CameraOptions& camera) {
  std::string error;
  if (!camera.IsValid(&error)) throw ConfigError(error);
  switch (camera.source) {
    case CameraSource::kVideo: return std::make_unique<VideoFileSource>(camera.video_path, camera.loop, camera.rate_hz);
    case CameraSource::kTestScene: return std::make_unique<TestSceneSource>(cv::Size(camera.width, camera.height), camera.rate_hz);
    case CameraSource::kSim:
    case CameraSource::kRemote: break;
  }
  throw ConfigError(std::string("camera.source = ") + CameraSourceName(camera.source) + " takes its frames from a robot");
}

}  // namespace gazed
