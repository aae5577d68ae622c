// The correlation tracker on synthetic frames: follows, predicts own motion, slips, is
// lost and reacquires from attention.
#include "tracking/tracker.h"

#include "tracking/gaze_controller.h"

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

namespace gazed::tracking {
namespace {

cv::Mat Frame(cv::Point2d target) {
  cv::Mat rgb(240, 320, CV_8UC3, cv::Scalar(90, 95, 100));
  for (int i = 0; i < 320; i += 40) cv::line(rgb, {i, 0}, {i + 60, 239}, cv::Scalar(120, 110, 90), 3);
  cv::circle(rgb, target, 9, cv::Scalar(30, 90, 220), cv::FILLED, cv::LINE_AA);
  cv::circle(rgb, target + cv::Point2d(3, -3), 3, cv::Scalar(240, 240, 240), cv::FILLED, cv::LINE_AA);
  return rgb;
}

TEST(TrackerTest, FollowsAMovingTargetToSubPixelAccuracy) {
  Tracker tracker;
  cv::Point2d target(100, 100);
  tracker.Commit(Frame(target), target, TargetSource::kRequest);
  double worst = 0;
  for (int frame = 0; frame < 40; ++frame) {
    target += cv::Point2d(2.3, 0.7);
    const TrackResult result = tracker.Update(Frame(target), {0, 0});
    ASSERT_EQ(result.state, TrackerState::kTracking) << "frame " << frame;
    worst = std::max(worst, cv::norm(result.pixel - target));
  }
  EXPECT_LT(worst, 1.0);
  EXPECT_EQ(tracker.source(), TargetSource::kRequest);
}

TEST(TrackerTest, APredictedShiftLetsItFollowJumpsBeyondItsSearchWindow) {
  Tracker tracker;
  cv::Point2d target(60, 120);
  tracker.Commit(Frame(target), target, TargetSource::kAttention);
  target += cv::Point2d(80, 0);  // a saccade moved the eyes
  EXPECT_LT(cv::norm(tracker.Update(Frame(target), {80, 0}).pixel - target), 1.0);
}

TEST(TrackerTest, SlipsThenIsLostThenReacquiresFromAttention) {
  Tracker::Options options;
  options.frames_to_lose = 2;
  Tracker tracker(options);
  const cv::Point2d target(160, 120);
  tracker.Commit(Frame(target), target, TargetSource::kAttention);
  const cv::Mat empty(240, 320, CV_8UC3, cv::Scalar(90, 95, 100));
  const TrackResult first = tracker.Update(empty, {0, 0});
  EXPECT_EQ(first.state, TrackerState::kSlipping);
  EXPECT_LT(first.correlation, options.slip_correlation);
  EXPECT_EQ(tracker.Update(empty, {0, 0}).state, TrackerState::kLost);
  const cv::Point2d locus(50, 60);
  const TrackResult again = tracker.Update(Frame(locus), {0, 0}, &locus);
  EXPECT_TRUE(again.reacquired);
  EXPECT_EQ(again.state, TrackerState::kTracking);
  EXPECT_EQ(tracker.Update(Frame(locus), {0, 0}).state, TrackerState::kTracking);
  EXPECT_STREQ(TrackerStateName(TrackerState::kLost), "lost");
  EXPECT_STREQ(GazeModeName(GazeMode::kFixate), "fixate");
}

TEST(TrackerTest, ATargetCarriedOutOfTheImageIsLostNotPinnedToTheEdge) {
  Tracker tracker;
  const cv::Point2d target(300, 120);
  tracker.Commit(Frame(target), target, TargetSource::kAttention);
  const TrackResult result = tracker.Update(Frame(target), {40, 0});  // the eyes turned away from it
  EXPECT_EQ(result.state, TrackerState::kLost);
  EXPECT_EQ(result.loss, TrackLoss::kOutOfView);
  EXPECT_STREQ(TrackLossName(result.loss), "left the view");
  EXPECT_EQ(tracker.Update(Frame(target), {0, 0}).loss, TrackLoss::kNone) << "reported once, when it happens";
}

TEST(TrackerTest, AFeaturelessPatchIsNotATarget) {
  Tracker tracker;
  const cv::Mat wall(240, 320, CV_8UC3, cv::Scalar(90, 95, 100));
  EXPECT_FALSE(tracker.Commit(wall, {160, 120}, TargetSource::kAttention));
  EXPECT_EQ(tracker.state(), TrackerState::kLost);
  EXPECT_EQ(tracker.loss(), TrackLoss::kFeatureless);
  const cv::Point2d locus(100, 100);
  EXPECT_FALSE(tracker.Update(wall, {0, 0}, &locus).reacquired) << "nothing there to reacquire";
  EXPECT_TRUE(tracker.Commit(Frame(locus), locus, TargetSource::kAttention));
}


TEST(TrackerTest, OptionsNameEachFieldOutOfRange) {
  Tracker::Options options;
  EXPECT_TRUE(options.IsValid(nullptr));
  options.template_px = 1;
  options.slip_correlation = 1.5;
  options.frames_to_lose = 0;
  options.min_contrast = -1;
  std::string error;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_EQ(error, "template_px 1 is not odd and >= 3; slip_correlation 1.5 is not in [-1, 1]; "
                   "frames_to_lose 0 is not > 0; min_contrast -1 is not >= 0");
  EXPECT_THROW(Tracker{options}, std::invalid_argument);
}

}  // namespace
}  // namespace gazed::tracking
