// Forward kinematics of the head against the simulator's own eye poses, and the inverse
// pieces (fixating a point, orienting the neck) against the forward ones.
#include "tracking/head_geometry.h"

#include <random>

#include <gtest/gtest.h>

#include "robot_sim/sim_world.h"

namespace gazed::tracking {
namespace {

TEST(HeadGeometryTest, EyePosesMatchTheSimulatorForRandomJointAngles) {
  sim::SimWorld world(sim::LoadScene(std::string(GAZED_SCENE_DIR) + "/four_objects.json"));
  std::mt19937 random(5);
  const HeadGeometry geometry;
  for (int trial = 0; trial < 6; ++trial) {
    JointAngles q{};
    for (int j = 0; j < kJointCount; ++j) {
      const sim::JointServo::Options& p = sim::HeadJointOptions(static_cast<sim::HeadJoint>(j));
      q[j] = std::uniform_real_distribution<double>(0.8 * p.min_rad, 0.8 * p.max_rad)(random);
      world.SetHeadPosition(static_cast<sim::HeadJoint>(j), q[j]);
    }
    world.Step(1500);
    // Compare at the angles the joints actually reached (servos settle within a hair).
    for (int j = 0; j < kJointCount; ++j) q[j] = world.head_joint(static_cast<sim::HeadJoint>(j)).q_rad;
    for (Side side : {Side::kLeft, Side::kRight}) {
      const Eigen::Isometry3d ours = X_TorsoEye(geometry, q, side);
      const Eigen::Isometry3d truth = world.X_WorldEye(side == Side::kLeft ? sim::Eye::kLeft : sim::Eye::kRight);
      EXPECT_LT((ours.translation() - truth.translation()).norm(), 1e-6) << "trial " << trial;
      EXPECT_LT((ours.linear() - truth.linear()).norm(), 1e-6) << "trial " << trial;
    }
  }
}

TEST(HeadGeometryTest, FixatedEyesPutThePointOnBothOpticalAxes) {
  const HeadGeometry geometry;
  std::mt19937 random(7);
  std::uniform_real_distribution<double> neck(-0.4, 0.4), offset(-0.3, 0.3);
  for (int trial = 0; trial < 50; ++trial) {
    JointAngles q{};
    At(q, Joint::kNeckPan) = neck(random);
    At(q, Joint::kNeckTilt) = neck(random);
    At(q, Joint::kHeadRoll) = 0.5 * neck(random);
    const Eigen::Vector3d p(0.6, offset(random), 1.0 + offset(random));
    const EyeAngles eyes = FixateEyes(geometry, q, p);
    At(q, Joint::kEyeTilt) = eyes.tilt;
    At(q, Joint::kLeftEyePan) = eyes.left_pan;
    At(q, Joint::kRightEyePan) = eyes.right_pan;
    for (Side side : {Side::kLeft, Side::kRight}) {
      const Eigen::Vector3d p_C = X_TorsoEye(geometry, q, side).inverse() * p;
      EXPECT_GT(p_C.z(), 0);
      EXPECT_NEAR(p_C.x() / p_C.z(), 0, 1e-9);
      EXPECT_NEAR(p_C.y() / p_C.z(), 0, 1e-9);
    }
    EXPECT_LT(eyes.left_pan, eyes.right_pan) << "a near point makes the eyes converge";
  }
}

TEST(HeadGeometryTest, OrientedNeckCentresTheEyes) {
  const HeadGeometry geometry;
  const Eigen::Vector3d p(0.5, 0.3, 0.8);
  JointAngles q{};
  const std::array<double, 2> neck = OrientNeck(geometry, q, p);
  At(q, Joint::kNeckPan) = neck[0];
  At(q, Joint::kNeckTilt) = neck[1];
  const EyeAngles eyes = FixateEyes(geometry, q, p);
  EXPECT_NEAR(eyes.tilt, 0, 1e-3);
  EXPECT_NEAR(0.5 * (eyes.left_pan + eyes.right_pan), 0, 1e-3);
  EXPECT_GT(neck[0], 0) << "the point is to the left";
  EXPECT_GT(neck[1], 0) << "and below: the neck tilts down";
}

}  // namespace
}  // namespace gazed::tracking
