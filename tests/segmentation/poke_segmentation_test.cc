#include "segmentation/poke_segmentation.h"

#include <gtest/gtest.h>

#include "segmentation/apparent_motion.h"
#include "segmentation/manipulator_segmentation.h"
#include "tests/segmentation/synthetic_poke.h"

namespace gazed::segmentation {
namespace {

using testing::SyntheticPoke;

struct Played {
  std::vector<cv::Mat> frames, motion;
};

Played Play(const SyntheticPoke& poke) {
  Played p;
  p.frames = poke.Render();
  ApparentMotion model;
  for (const cv::Mat& f : p.frames) p.motion.push_back(model.Update(f));
  return p;
}

PokeSegmentation SegmentAtContact(const SyntheticPoke& poke) {
  const Played p = Play(poke);
  const auto c = static_cast<size_t>(poke.ContactFrame());
  return SegmentPoke({{p.motion[c - 2], p.motion[c - 1]}, {p.motion[c], p.motion[c + 1]}, p.frames[c - 1], p.frames[c]});
}

// IoU with the object as it is at contact, and how much of the figure is arm.
void ExpectCutOut(const SyntheticPoke& poke, double min_iou) {
  const PokeSegmentation s = SegmentAtContact(poke);
  ASSERT_EQ(s.refused, "");
  const int c = poke.ContactFrame();
  EXPECT_GT(MaskIoU(s.mask, poke.ObjectMask(c)), min_iou);
  EXPECT_LT(cv::countNonZero(s.mask & poke.ArmMask(c - 1)), 0.05 * cv::countNonZero(s.mask));
}

TEST(PokeSegmentationTest, ThePushedObjectIsCutOutWithoutTheArm) { ExpectCutOut(SyntheticPoke{}, 0.8); }

TEST(PokeSegmentationTest, AnObjectTheColourOfTheTableIsCutOutToo) {
  SyntheticPoke poke;
  poke.object_colour = poke.background + cv::Scalar(14, 14, 14);  // camouflaged: colour alone cannot tell it
  ExpectCutOut(poke, 0.75);
}

TEST(PokeSegmentationTest, OnATexturedBackgroundTheFigureStaysOnTheObject) {
  SyntheticPoke poke;
  poke.textured_background = true;
  ExpectCutOut(poke, 0.75);
}

// The motion of the object's first slip, in the frame before contact, is not the arm's:
// only what the arm's motion the frame before reaches is.
TEST(PokeSegmentationTest, AnObjectThatGivesWayBeforeContactIsNotTakenForTheArm) {
  SyntheticPoke poke;
  poke.gives_way_px = 2;
  ExpectCutOut(poke, 0.75);
}

TEST(PokeSegmentationTest, APokeThatMovesNothingIsRefusedWithAReason) {
  SyntheticPoke poke;
  poke.with_object = false;
  const PokeSegmentation s = SegmentAtContact(poke);
  EXPECT_TRUE(s.mask.empty());
  EXPECT_EQ(s.refused, "no motion after contact but the arm's: the poke did not move anything");
}

TEST(PokeSegmentationTest, TheArmIsSegmentedFromTheFramesBeforeContact) {
  SyntheticPoke poke;
  poke.textured_background = true;
  const Played p = Play(poke);
  const auto c = static_cast<size_t>(poke.ContactFrame());
  const ManipulatorSegmentation arm =
      SegmentManipulator({p.frames[c - 3], p.frames[c - 2], p.frames[c - 1]});
  ASSERT_EQ(arm.refused, "");
  EXPECT_EQ(arm.velocity_px, cv::Point(poke.speed_px, 0));
  EXPECT_GT(MaskIoU(arm.mask, poke.ArmMask(static_cast<int>(c) - 1)), 0.6);
  EXPECT_LT(cv::countNonZero(arm.mask & poke.ObjectMask(static_cast<int>(c) - 1)), 0.05 * cv::countNonZero(arm.mask));
}

// Motion maps drawn directly: the arm a bar below, and after contact a V of moving
// faces, as the camouflaged cube gives (its top, between the arms of the V, shows none).
// The still frame is textured, so the cut itself hugs the V.
TEST(PokeSegmentationTest, TheFigureIsFilledOutToItsConvexHull) {
  cv::Mat rgb(240, 320, CV_8UC3);
  cv::randu(rgb, cv::Scalar::all(0), cv::Scalar::all(255));
  cv::Mat arm = cv::Mat::zeros(240, 320, CV_32FC1), after = arm.clone();
  cv::rectangle(arm, cv::Rect(150, 200, 12, 30), cv::Scalar(20), cv::FILLED);
  const std::vector<cv::Point> v{{140, 100}, {160, 130}, {180, 100}};
  cv::polylines(after, v, false, cv::Scalar(20), 8);
  PokeSegmentationOptions options;
  options.refine.iterations = 0;  // the hull alone
  options.convex = false;
  const PokeSegmentation as_cut = SegmentPoke({{arm, arm}, {after, after}, rgb, rgb}, options);
  options.convex = true;
  const PokeSegmentation filled = SegmentPoke({{arm, arm}, {after, after}, rgb, rgb}, options);
  ASSERT_EQ(as_cut.refused, "");
  ASSERT_EQ(filled.refused, "");
  const cv::Point notch(160, 108);  // inside the V, no motion there
  EXPECT_EQ(as_cut.mask.at<uchar>(notch), 0);
  EXPECT_EQ(filled.mask.at<uchar>(notch), 255);
  EXPECT_EQ(cv::countNonZero(as_cut.mask & ~filled.mask), 0) << "the hull only adds";
  EXPECT_EQ(filled.mask.at<uchar>(90, 160), 0) << "nothing above the V's ends";
}

TEST(PokeSegmentationTest, MismatchedInputsAndBadOptionsAreRefused) {
  const cv::Mat motion = cv::Mat::zeros(240, 320, CV_32FC1), rgb(240, 320, CV_8UC3);
  EXPECT_THROW(SegmentPoke({{motion, motion}, {cv::Mat::zeros(10, 10, CV_32FC1)}, rgb, rgb}), std::invalid_argument);
  EXPECT_THROW(SegmentPoke({{motion, motion}, {motion}, cv::Mat(240, 320, CV_8UC1), rgb}), std::invalid_argument);
  EXPECT_THROW(SegmentPoke({{motion, motion}, {motion}, rgb, cv::Mat(120, 160, CV_8UC3)}), std::invalid_argument)
      << "the contact frame is the size of the others";
  EXPECT_THROW(SegmentPoke({{motion}, {motion}, rgb, rgb}), std::invalid_argument) << "two frames before contact";
  PokeSegmentationOptions options;
  options.cut.assigned_factor = 0;
  options.max_area_fraction = 2;
  options.refine.margin_px = 0;
  std::string error;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_EQ(error, "refine.margin_px 0 is not in [1, 32]; max_area_fraction 2 is not in (0, 1]; cut.assigned_factor 0 is not >= 1");
  EXPECT_THROW(SegmentManipulator({rgb, rgb}), std::invalid_argument) << "three frames";
}

}  // namespace
}  // namespace gazed::segmentation
