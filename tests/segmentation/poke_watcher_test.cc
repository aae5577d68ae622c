#include "segmentation/poke_watcher.h"

#include <gtest/gtest.h>

#include "segmentation/manipulator_segmentation.h"
#include "tests/segmentation/synthetic_poke.h"

namespace gazed::segmentation {
namespace {

using testing::SyntheticPoke;

// The object on the fixation, where the watcher looks for contact.
SyntheticPoke Fixated() {
  SyntheticPoke poke;
  poke.object = cv::Rect(145, 100, 40, 40);
  return poke;
}

TEST(PokeWatcherTest, FramesAsTheyComeGiveTheContactTheObjectAndTheArm) {
  const SyntheticPoke poke = Fixated();
  PokeWatcher watcher;
  std::optional<PokeWatchResult> result;
  int returned_at = -1;
  const std::vector<cv::Mat> frames = poke.Render();
  for (size_t f = 0; f < frames.size(); ++f) {
    if (auto r = watcher.Add(frames[f])) result = std::move(r), returned_at = static_cast<int>(f);
  }
  ASSERT_TRUE(result.has_value());
  const int c = poke.ContactFrame();
  EXPECT_NEAR(result->contact_frame, c, 1);
  EXPECT_EQ(returned_at, result->contact_frame + 1) << "on the frame after contact";
  EXPECT_TRUE(watcher.done());
  ASSERT_EQ(result->object.refused, "");
  EXPECT_GT(MaskIoU(result->object.mask, poke.ObjectMask(result->contact_frame)), 0.7);
  ASSERT_EQ(result->frames_before.size(), 3u);
  const ManipulatorSegmentation arm = SegmentManipulator(result->frames_before);
  ASSERT_EQ(arm.refused, "");
  EXPECT_GT(MaskIoU(arm.mask, poke.ArmMask(result->contact_frame - 1)), 0.5);
  EXPECT_EQ(cv::norm(result->contact_rgb, frames[static_cast<size_t>(result->contact_frame)], cv::NORM_INF), 0);
}

TEST(PokeWatcherTest, AnArmSweepingThroughNothingIsNoContact) {
  SyntheticPoke poke = Fixated();
  poke.with_object = false;
  PokeWatcher watcher;
  for (const cv::Mat& frame : poke.Render()) EXPECT_FALSE(watcher.Add(frame).has_value());
  EXPECT_FALSE(watcher.contact_frame().has_value());
  EXPECT_FALSE(watcher.done());
}

TEST(PokeWatcherTest, RefusesBadFramesAndOptions) {
  PokeWatchOptions bad;
  bad.watch_px = 1;
  bad.contact.bin_px = 0;
  bad.max_contacts = 0;
  try {
    PokeWatcher watcher(bad);
    FAIL() << "bad options were taken";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("watch_px"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("contact.bin_px"), std::string::npos) << error.what();
    EXPECT_NE(std::string(error.what()).find("max_contacts"), std::string::npos) << error.what();
  }
  PokeWatcher watcher;
  EXPECT_THROW(watcher.Add(cv::Mat()), std::invalid_argument);
  watcher.Add(cv::Mat(240, 320, CV_8UC3, cv::Scalar::all(0)));
  EXPECT_THROW(watcher.Add(cv::Mat(120, 160, CV_8UC3, cv::Scalar::all(0))), std::invalid_argument) << "another size";
}

}  // namespace
}  // namespace gazed::segmentation
