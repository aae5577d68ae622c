// flattrack-eval's stand-in for truth on real video: two trackers' agreement, re-based to
// the first frame both have a pose.
#include "clients/flattrack_eval/pose_agreement.h"

#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

namespace gazed::flattrack_eval {
namespace {

using headpose::EulerDeg;

std::vector<EulerDeg> Turning(int frames, double offset_yaw = 0) {
  std::vector<EulerDeg> out;
  for (int i = 0; i < frames; ++i) out.push_back({offset_yaw + 0.5 * i, 0, 0});
  return out;
}

TEST(PoseAgreementTest, AConstantZeroOffsetIsRebasedAway) {
  const std::vector<bool> all(40, true);
  const PoseAgreement agreement = ComparePoses(Turning(40, 20), all, Turning(40), all);
  EXPECT_EQ(agreement.both, 40);
  EXPECT_EQ(agreement.within, 40);
  EXPECT_NEAR(agreement.MeanAbs(), 0, 1e-9);
}

TEST(PoseAgreementTest, AnOffsetTakenLaterShowsOnThatAxisAndLeavesTheFloor) {
  std::vector<EulerDeg> drifting = Turning(40);
  for (size_t i = 20; i < drifting.size(); ++i) drifting[i].pitch = 20;  // as flat-track on franck.mp4
  const std::vector<bool> all(40, true);
  const PoseAgreement agreement = ComparePoses(drifting, all, Turning(40), all);
  EXPECT_EQ(agreement.both, 40);
  EXPECT_EQ(agreement.within, 20);
  EXPECT_NEAR(agreement.mean_abs[1], 10, 0.5);
  EXPECT_LT(agreement.mean_abs[0], 0.5);
}

TEST(PoseAgreementTest, OnlyFramesWhereBothHaveAPoseCountFromTheFirstSuch) {
  std::vector<bool> a_valid(10, true), b_valid(10, true);
  b_valid[0] = b_valid[1] = b_valid[2] = false;
  a_valid[6] = false;
  std::vector<EulerDeg> b = Turning(10);
  b[0].yaw = b[1].yaw = b[2].yaw = 90;  // held poses of frames without one: never compared
  const PoseAgreement agreement = ComparePoses(Turning(10), a_valid, b, b_valid);
  EXPECT_EQ(agreement.both, 6);
  EXPECT_NEAR(agreement.MeanAbs(), 0, 1e-9);
  EXPECT_NEAR(agreement.b[3].yaw, 0, 1e-9) << "re-based to frame 3, the first both have";

  const PoseAgreement none = ComparePoses(Turning(3), {false, true, false}, Turning(3), {true, false, false});
  EXPECT_EQ(none.both, 0);
  EXPECT_TRUE(none.a.empty());
}

TEST(PoseAgreementTest, LengthsThatDisagreeAreRefused) {
  EXPECT_THROW(ComparePoses(Turning(3), {true, true, true}, Turning(2), {true, true}), std::invalid_argument);
  EXPECT_THROW(ComparePoses(Turning(3), {true, true}, Turning(3), {true, true, true}), std::invalid_argument);
}

}  // namespace
}  // namespace gazed::flattrack_eval
