// Re-based per-axis errors and the looped stability run.
#include "headpose/pose_evaluation.h"

#include <cmath>

#include <gtest/gtest.h>

namespace gazed::headpose {
namespace {

TEST(HeadPoseConventionTest, EulerRoundTripsAndSignsMeanWhatTheHeaderSays) {
  for (const EulerDeg e : {EulerDeg{30, -20, 10}, EulerDeg{-40, 25, -25}, EulerDeg{5, 0, 0}}) {
    const EulerDeg back = EulerFromRotation(RotationFromEuler(e));
    EXPECT_NEAR(back.yaw, e.yaw, 1e-9);
    EXPECT_NEAR(back.pitch, e.pitch, 1e-9);
    EXPECT_NEAR(back.roll, e.roll, 1e-9);
  }
  const Eigen::Vector3d face(0, 0, -1);  // the face looks back at the camera at zero
  EXPECT_LT((RotationFromEuler({20, 0, 0}) * face).x(), 0) << "positive yaw: towards image left";
  EXPECT_GT((RotationFromEuler({0, 20, 0}) * face).y(), 0) << "positive pitch: down";
  EXPECT_GT((RotationFromEuler({0, 0, 20}) * Eigen::Vector3d::UnitX()).y(), 0) << "positive roll: clockwise";
}

TEST(PoseEvaluationTest, AConstantOffsetCostsNothingAfterRebasing) {
  std::vector<EulerDeg> truth, estimate;
  for (int i = 0; i < 50; ++i) {
    truth.push_back({20 * std::sin(i * 0.1), 0, 0});
    // The same motion seen by a tracker that took a 10 deg yaw as frontal.
    const Eigen::Matrix3d r = RotationFromEuler({10, 0, 0}) * RotationFromEuler(truth.back());
    estimate.push_back(EulerFromRotation(r));
  }
  const AxisErrors e = EvaluatePoses(estimate, truth);
  EXPECT_EQ(e.frames, 50);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(e.mae[a], 0, 1e-6);
}

TEST(PoseEvaluationTest, KnownErrorsGiveKnownMaeAndRms) {
  const std::vector<EulerDeg> truth(4, EulerDeg{});
  const std::vector<EulerDeg> estimate{{0, 0, 0}, {2, 0, 0}, {-2, 0, 0}, {4, 0, 0}};
  const AxisErrors e = EvaluatePoses(estimate, truth);
  EXPECT_NEAR(e.mae[0], 2.0, 1e-9);
  EXPECT_NEAR(e.rms[0], std::sqrt(24.0 / 4), 1e-9);
  EXPECT_NEAR(e.mae[1], 0, 1e-9);
  EXPECT_NEAR(EvaluatePoses(estimate, truth, 3, 4).mae[0], 4.0, 1e-9) << "one frame, still re-based to frame 0";
  ErrorAccumulator sum;
  sum.Add(e);
  sum.Add(EvaluatePoses(truth, truth));
  EXPECT_NEAR(sum.Total().mae[0], 1.0, 1e-9) << "every frame weighs the same";
  EXPECT_THROW(EvaluatePoses(estimate, {EulerDeg{}}), std::invalid_argument);
  EXPECT_THROW(EvaluatePoses(estimate, truth, 2, 9), std::invalid_argument);
}

TEST(PoseEvaluationTest, LoopedRunPlaysForwardAndBack) {
  const std::vector<int> order = LoopedFrameOrder(3, 2);
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 1, 0, 1, 2, 1, 0}));
  const auto spans = LoopIterationSpans(3, 2);
  ASSERT_EQ(spans.size(), 2u);
  EXPECT_EQ(spans[0], (std::pair<size_t, size_t>{0, 5}));
  EXPECT_EQ(spans[1], (std::pair<size_t, size_t>{5, 9}));
  EXPECT_EQ(LoopedFrameOrder(200, 20).size(), 200u + 39u * 199u);
  EXPECT_THROW(LoopedFrameOrder(1, 20), std::invalid_argument);
}

}  // namespace
}  // namespace gazed::headpose
