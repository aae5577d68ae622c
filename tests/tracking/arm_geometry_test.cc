// The arm's own model against the simulator's flipper, and reaching against the model.
#include "tracking/arm_geometry.h"

#include <random>

#include <gtest/gtest.h>

#include "robot_sim/sim_world.h"

namespace gazed::tracking {
namespace {

TEST(ArmGeometryTest, DefaultsAreTheSimulatedRobots) {
  const ArmGeometry geometry;
  EXPECT_TRUE(geometry.IsValid(nullptr));
  EXPECT_DOUBLE_EQ(geometry.shoulder_height_m, sim::RobotGeometry::kShoulderHeight);
  EXPECT_DOUBLE_EQ(geometry.shoulder_offset_m, sim::RobotGeometry::kShoulderOffset);
  EXPECT_DOUBLE_EQ(geometry.upper_arm_m, sim::RobotGeometry::kUpperArm);
  EXPECT_DOUBLE_EQ(geometry.forearm_m, sim::RobotGeometry::kForearm);
  EXPECT_DOUBLE_EQ(geometry.flipper_m, sim::RobotGeometry::kFlipper);
  for (int j = 0; j < kArmJointCount; ++j) {
    const sim::SeaJoint::Options& sea = sim::ArmJointOptions(static_cast<sim::ArmJoint>(j));
    EXPECT_NEAR(geometry.min_rad[j], sea.min_rad, 1e-4) << sim::ArmJointName(static_cast<sim::ArmJoint>(j));
    EXPECT_NEAR(geometry.max_rad[j], sea.max_rad, 1e-4) << sim::ArmJointName(static_cast<sim::ArmJoint>(j));
  }
}

TEST(ArmGeometryTest, InvalidGeometryNamesTheField) {
  ArmGeometry geometry;
  geometry.forearm_m = 0;
  geometry.min_rad[3] = 3;
  std::string error;
  EXPECT_FALSE(geometry.IsValid(&error));
  EXPECT_NE(error.find("forearm_m"), std::string::npos) << error;
  EXPECT_NE(error.find("joint 3"), std::string::npos) << error;
}

TEST(ArmGeometryTest, FlipperTipMatchesTheSimulatorForRandomJointAngles) {
  sim::SimWorld world(sim::LoadScene(std::string(GAZED_SCENE_DIR) + "/four_objects.json"));
  const ArmGeometry geometry;
  std::mt19937 random(11);
  for (int trial = 0; trial < 4; ++trial) {
    for (sim::Arm arm : {sim::Arm::kLeft, sim::Arm::kRight}) {
      for (int j = 0; j < kArmJointCount; ++j) {
        const auto joint = static_cast<sim::ArmJoint>(j);
        world.SetArmPosition(arm, joint, std::uniform_real_distribution<double>(0.0, 0.5)(random));
      }
    }
    world.Step(1500);
    for (sim::Arm arm : {sim::Arm::kLeft, sim::Arm::kRight}) {
      ArmAngles q{};
      for (int j = 0; j < kArmJointCount; ++j) q[j] = world.arm_joint(arm, static_cast<sim::ArmJoint>(j)).q_rad;
      const ArmSide side = arm == sim::Arm::kLeft ? ArmSide::kLeft : ArmSide::kRight;
      EXPECT_LT((FlipperTip(geometry, side, q) - world.hand_position(arm)).norm(), 1e-6)
          << "trial " << trial << ", " << sim::ArmName(arm) << " arm";
      EXPECT_LT((ArmPolyline(geometry, side, q).back() - world.hand_position(arm)).norm(), 1e-6);
    }
  }
}

TEST(ArmGeometryTest, ReachesPointsOnTheTableAndSaysWhenOutOfReach) {
  const ArmGeometry geometry;
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.45, 0.15, 0.78), Eigen::Vector3d(0.40, -0.05, 0.80)}) {
    for (ArmSide side : {ArmSide::kLeft, ArmSide::kRight}) {
      double error_m = 1;
      const ArmAngles q = SolveReach(geometry, side, p, ArmAngles{}, &error_m);
      EXPECT_LT(error_m, 1e-3);
      EXPECT_LT((FlipperTip(geometry, side, q) - p).norm(), 1e-3);
      for (int j = 0; j < kArmJointCount; ++j) {
        EXPECT_GE(q[j], geometry.min_rad[j]);
        EXPECT_LE(q[j], geometry.max_rad[j]);
      }
    }
  }
  double error_m = 0;
  SolveReach(geometry, ArmSide::kLeft, Eigen::Vector3d(1.5, 0.2, 0.8), ArmAngles{}, &error_m, ReachPosture::kWristRaised);
  EXPECT_GT(error_m, 0.5) << "1.5 m away is beyond the arm's 0.7 m";
}

// The raised posture keeps the tip on the point while, call by call (as waypoints held a
// moment), the wrist rises above it: the flipper hangs rather than the forearm lying on
// the table.
TEST(ArmGeometryTest, TheRaisedPostureReachesTheSamePointsWithTheWristAbove) {
  const ArmGeometry geometry;
  for (const Eigen::Vector3d& p : {Eigen::Vector3d(0.45, 0.15, 0.78), Eigen::Vector3d(0.58, 0.14, 0.79)}) {
    double plain_m = 1, raised_m = 1;
    const ArmAngles plain = SolveReach(geometry, ArmSide::kLeft, p, ArmAngles{}, &plain_m);
    ArmAngles raised = plain;
    for (int call = 0; call < 40; ++call) {
      raised = SolveReach(geometry, ArmSide::kLeft, p, raised, &raised_m, ReachPosture::kWristRaised);
      ASSERT_LT(raised_m, 1e-3) << "call " << call;
    }
    const auto wrist_above = [&](const ArmAngles& q) {
      const auto arm = ArmPolyline(geometry, ArmSide::kLeft, q);
      return arm[2].z() - arm[3].z();
    };
    EXPECT_GT(wrist_above(raised), 0.09) << p.transpose();
    EXPECT_GT(wrist_above(raised), wrist_above(plain) + 0.05) << p.transpose();
  }
}

}  // namespace
}  // namespace gazed::tracking
