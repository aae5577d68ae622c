// FlatTrack end to end on a synthetic person: detection by motion, outline, mesh,
// frontal re-initialisation and the pose it gives.

#include "headpose/flat_track.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "headpose/draw_flat_track.h"
#include "tests/headpose/synthetic_images.h"

namespace gazed::headpose {
namespace {

using testing::FaceSprite;
using testing::PersonFrame;
using testing::Texture;

FlatTrackOptions SymmetryOnly() {
  FlatTrackOptions p;
  p.frontal.cascade_path.clear();  // a cartoon face is not for Viola-Jones
  return p;
}

class SyntheticPerson {
 public:
  SyntheticPerson() {
    cv::cvtColor(Texture({320, 240}, 50, 200, 2.0, 11), background_, cv::COLOR_GRAY2RGB);
    cv::Mat shirt = Texture({160, 120}, 20, 120, 2.0, 12);
    cv::merge(std::vector<cv::Mat>{shirt * 0.5, shirt, shirt * 1.6}, shirt_);
    face_ = FaceSprite(30, 0, face_mask_, 13);
  }
  cv::Mat Frame(cv::Point2f head, double roll_deg) const {
    return PersonFrame(background_, shirt_, face_, face_mask_, head, roll_deg);
  }

 private:
  cv::Mat background_, shirt_, face_, face_mask_;
};

TEST(FlatTrackTest, DetectsAWalkingPersonAndReinitialisesOnTheFrontalFace) {
  const SyntheticPerson person;
  FlatTrack tracker(SymmetryOnly());
  HeadPoseEstimate e;
  int reinitialisations = 0;
  constexpr double kRoll = 8;
  for (int f = 0; f < 40; ++f) {
    // Walks in from the left, then stands still, head tilted.
    const cv::Point2f head(std::min(100.f + 4.f * f, 160.f), 90);
    e = tracker.Track(person.Frame(head, kRoll));
    reinitialisations += e.reinitialised;
  }
  ASSERT_TRUE(e.tracked);
  const FlatTrackState& st = tracker.state();
  EXPECT_NEAR(st.outline.center.x, 160, 6);
  EXPECT_NEAR(st.outline.center.y, 90, 8);
  EXPECT_GT(st.mesh.size(), 20u);
  EXPECT_GT(reinitialisations, 0);
  ASSERT_TRUE(e.oriented);
  EXPECT_NEAR(e.euler.roll, kRoll, 4);
  EXPECT_NEAR(e.euler.yaw, 0, 8);
  EXPECT_NEAR(e.euler.pitch, 0, 12);
  EXPECT_GT(e.confidence, 0.3);
  EXPECT_LE(e.confidence, 1.0);
  EXPECT_GT(e.position.z(), 0);
  // Drawing touches the frame where the head is.
  cv::Mat frame = person.Frame({160, 90}, kRoll), drawn = frame.clone();
  DrawFlatTrack(drawn, st);
  EXPECT_GT(cv::norm(frame, drawn, cv::NORM_L1), 0);
}

TEST(FlatTrackTest, StaticSceneHasNoHead) {
  const SyntheticPerson person;
  FlatTrack tracker(SymmetryOnly());
  for (int f = 0; f < 5; ++f) {
    const HeadPoseEstimate e = tracker.Track(person.Frame({160, 90}, 0));
    EXPECT_FALSE(e.tracked);
    EXPECT_EQ(e.confidence, 0);
  }
}

// A head that is never oriented (no face is symmetric enough here) is dropped after
// hold_frames and found afresh: its mesh never grows older than that.
TEST(FlatTrackTest, AHeadNeverOrientedIsSearchedForAgain) {
  const SyntheticPerson person;
  int oldest[2] = {0, 0};
  for (const int hold : {3, 1000}) {
    FlatTrackOptions p = SymmetryOnly();
    p.frontal.min_symmetry = 2;  // never frontal
    p.hold_frames = hold;
    FlatTrack tracker(p);
    int tracked = 0;
    for (int f = 0; f < 40; ++f) {
      const HeadPoseEstimate e = tracker.Track(person.Frame({100.f + 3.f * static_cast<float>(f), 90}, 0));
      EXPECT_FALSE(e.oriented);
      tracked += e.tracked;
      for (const MeshNode& n : tracker.state().mesh) oldest[hold == 3] = std::max(oldest[hold == 3], n.age);
    }
    EXPECT_GT(tracked, 20) << hold;
  }
  EXPECT_LE(oldest[true], 5);
  EXPECT_GT(oldest[false], 15);
}

TEST(FlatTrackTest, InvalidInputIsRefused) {
  FlatTrack tracker(SymmetryOnly());
  try {
    tracker.Track(cv::Mat());
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "FlatTrack::Track: empty image");
  }
  try {
    tracker.Track(cv::Mat(240, 320, CV_8UC1, cv::Scalar(0)));
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "FlatTrack::Track: expected a CV_8UC3 RGB image, got type 0 with 1 channels");
  }
  FlatTrackOptions bad = SymmetryOnly();
  bad.focal_px = 0;
  EXPECT_THROW(FlatTrack{bad}, std::invalid_argument);
}


TEST(FlatTrackTest, OptionsNameEachFieldOutOfRangeAfterItsPart) {
  FlatTrackOptions options;
  std::string error;
  EXPECT_TRUE(options.IsValid(&error)) << error;
  options.focal_px = 0;
  options.head.b = -1;
  options.darkness_weight = 1.5;
  options.outline.num_probes = 2;
  options.frontal.max_box_offset = -0.1;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_EQ(error, "focal_px 0 is not > 0; head.b -1 is not > 0; darkness_weight 1.5 is not in [0, 1]; "
                   "outline.num_probes 2 is not >= 5; frontal.max_box_offset -0.1 is not >= 0");
  EXPECT_THROW(FlatTrack{options}, std::invalid_argument);
}

}  // namespace
}  // namespace gazed::headpose
