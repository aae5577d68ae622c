#include "segmentation/apparent_motion.h"

#include <gtest/gtest.h>

#include "tests/segmentation/synthetic_poke.h"

namespace gazed::segmentation {
namespace {

using testing::SyntheticPoke;

TEST(ApparentMotionTest, CameraNoiseIsNotMotionButAStruckObjectIs) {
  SyntheticPoke poke;
  const std::vector<cv::Mat> frames = poke.Render();
  ApparentMotion motion;
  const int contact = poke.ContactFrame();
  cv::Mat before, after;
  for (int f = 0; f <= contact + 1; ++f) {
    const cv::Mat m = motion.Update(frames[static_cast<size_t>(f)]);
    if (f == 0) {
      EXPECT_EQ(cv::countNonZero(m), 0) << "nothing to compare the first frame with";
    }
    if (f == contact - 1) before = m;
    if (f == contact + 1) after = m;
  }
  EXPECT_EQ(motion.frames(), 10);
  // Away from the arm and the object, noise alone: well under 1% of pixels look moving.
  const cv::Rect quiet(0, 0, 320, 80);
  EXPECT_LT(cv::countNonZero(before(quiet) > 5.0), 0.01 * quiet.area());
  // The object's leading and trailing edges have moved by now.
  const cv::Rect at = poke.ObjectAt(contact + 1);
  EXPECT_GT(after.at<float>(at.y + 20, at.x + at.width - 2), 5.0f);
  EXPECT_GT(after.at<float>(at.y + 20, at.x - 2), 5.0f);
}

TEST(ApparentMotionTest, RefusesBadFramesAndOptions) {
  ApparentMotion motion;
  EXPECT_THROW(motion.Update(cv::Mat()), std::invalid_argument);
  EXPECT_THROW(motion.Update(cv::Mat(10, 10, CV_8UC1)), std::invalid_argument);
  motion.Update(cv::Mat(10, 10, CV_8UC3, cv::Scalar(1, 2, 3)));
  EXPECT_THROW(motion.Update(cv::Mat(12, 10, CV_8UC3)), std::invalid_argument) << "a change of size needs Reset()";
  motion.Reset();
  EXPECT_NO_THROW(motion.Update(cv::Mat(12, 10, CV_8UC3, cv::Scalar(0, 0, 0))));
  ApparentMotionOptions options;
  options.history_frames = 1;
  options.min_sigma = 0;
  std::string error;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_EQ(error, "history_frames 1 is not in [2, 100]; min_sigma 0 is not > 0");
}

}  // namespace
}  // namespace gazed::segmentation
