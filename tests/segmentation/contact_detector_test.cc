#include "segmentation/contact_detector.h"

#include <optional>

#include <gtest/gtest.h>

#include "segmentation/apparent_motion.h"
#include "tests/segmentation/synthetic_poke.h"

namespace gazed::segmentation {
namespace {

using testing::SyntheticPoke;

// The first frame at which the detector calls a contact, or -1.
int FirstContact(const SyntheticPoke& poke, const cv::Rect& near = {}) {
  ApparentMotion motion;
  ContactDetector detector;
  const std::vector<cv::Mat> frames = poke.Render();
  for (size_t f = 0; f < frames.size(); ++f) {
    if (detector.Update(motion.Update(frames[f]), near)) return static_cast<int>(f);
  }
  return -1;
}

TEST(ContactDetectorTest, TheImpactIsFoundWithinAFrameOfIt) {
  SyntheticPoke poke;
  const int found = FirstContact(poke);
  EXPECT_GE(found, poke.ContactFrame());
  EXPECT_LE(found, poke.ContactFrame() + 1);
}

TEST(ContactDetectorTest, TheArmSweepingThroughEmptySpaceIsNoContact) {
  SyntheticPoke poke;
  poke.with_object = false;
  EXPECT_EQ(FirstContact(poke), -1);
  poke.textured_background = true;
  EXPECT_EQ(FirstContact(poke), -1);
}

TEST(ContactDetectorTest, ATexturedBackgroundDoesNotHideTheImpact) {
  SyntheticPoke poke;
  poke.textured_background = true;
  const int found = FirstContact(poke);
  EXPECT_GE(found, poke.ContactFrame());
  EXPECT_LE(found, poke.ContactFrame() + 1);
}

TEST(ContactDetectorTest, MotionAwayFromWhereItLooksDoesNotCount) {
  SyntheticPoke poke;
  EXPECT_EQ(FirstContact(poke, cv::Rect(0, 0, 60, 40)), -1);
  EXPECT_GE(FirstContact(poke, poke.object), poke.ContactFrame());
}

// A small object moves only within the arm's reach of the motion before it: an arm that
// could spread anywhere within that reach would hide it; the arm carried on at its velocity
// does not.
TEST(ContactDetectorTest, TheArmIsFollowedSoASmallObjectGivingWayBesideItIsSeen) {
  SyntheticPoke poke;
  poke.object = cv::Rect(170, 100, 16, 16);
  const int found = FirstContact(poke);
  EXPECT_GE(found, poke.ContactFrame());
  EXPECT_LE(found, poke.ContactFrame() + 1);
}

TEST(ContactDetectorTest, RefusesBadOptionsByName) {
  ContactOptions options;
  options.bin_px = 1;
  options.bin_fraction = 0;
  std::string error;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_EQ(error, "bin_px 1 is not in [2, 64]; bin_fraction 0 is not in (0, 1]");
  EXPECT_THROW(ContactDetector{options}, std::invalid_argument);
  ContactDetector detector;
  EXPECT_THROW(detector.Update(cv::Mat(10, 10, CV_8UC1)), std::invalid_argument);
}

}  // namespace
}  // namespace gazed::segmentation
