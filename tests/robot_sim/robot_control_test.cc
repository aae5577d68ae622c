// Head servos and series-elastic arms in the Simbody world: steps settle inside the
// limits, eyes are faster than the neck, spring deflection tracks torque, bad commands
// are refused without changing anything.
#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "robot_sim/sim_world.h"

namespace gazed::sim {
namespace {

SceneSpec EmptyTable() { return ParseScene("{}", "empty"); }

// Steps until the joint is within `tolerance` of `target` and stays there for 0.2 s.
// Returns the settling time, s, and the largest excursion seen in `peak`.
double SettleHead(SimWorld& world, HeadJoint joint, double target, double tolerance, double* peak) {
  const double start = world.time_s();
  double settled_since = -1;
  *peak = world.head_joint(joint).q_rad;
  while (world.time_s() - start < 5) {
    world.Step(5);
    const double q = world.head_joint(joint).q_rad;
    *peak = std::abs(q) > std::abs(*peak) ? q : *peak;
    if (std::abs(q - target) > tolerance) {
      settled_since = -1;
    } else if (settled_since < 0) {
      settled_since = world.time_s();
    } else if (world.time_s() - settled_since > 0.2) {
      return settled_since - start;
    }
  }
  return std::numeric_limits<double>::infinity();
}

TEST(HeadControlTest, StepsSettleWithinLimitsAndEyesAreFasterThanTheNeck) {
  SimWorld world(EmptyTable());
  const double limit = HeadJointOptions(HeadJoint::kNeckPan).max_rad;
  world.SetHeadPosition(HeadJoint::kNeckPan, limit);  // a step right to the limit
  double peak = 0;
  const double neck_time = SettleHead(world, HeadJoint::kNeckPan, limit, 0.01, &peak);
  EXPECT_LT(neck_time, 3.0);
  EXPECT_LE(peak, limit + 0.02) << "overshoot past the joint limit";

  const double eye_target = 0.3;
  world.SetHeadPosition(HeadJoint::kLeftEyePan, eye_target);
  const double eye_time = SettleHead(world, HeadJoint::kLeftEyePan, eye_target, 0.01, &peak);
  EXPECT_LT(eye_time, neck_time / 3) << "eyes " << eye_time << " s, neck " << neck_time << " s";
}

TEST(HeadControlTest, VelocityControlStopsAtTheLimitAndTheGyroSeesIt) {
  SimWorld world(EmptyTable());
  world.SetHeadVelocity(HeadJoint::kNeckPan, 1.0);
  world.Step(300);
  // The head is tilted down, so the pan shows on the gyro's x and z axes, not y.
  const Eigen::Vector3d gyro = world.gyro_rad_s();
  EXPECT_NEAR(gyro.norm(), 1.0, 0.15);
  EXPECT_NEAR(gyro.y(), 0, 0.05);
  world.Step(3000);
  const double q = world.head_joint(HeadJoint::kNeckPan).q_rad;
  EXPECT_NEAR(q, HeadJointOptions(HeadJoint::kNeckPan).max_rad, 0.02);
  EXPECT_NEAR(world.gyro_rad_s().norm(), 0, 0.05);
}

TEST(ArmControlTest, SpringDeflectionTracksCommandedTorque) {
  SimWorld world(EmptyTable());
  // Force control alone, the forearm pressed against its end stop so it holds still.
  const double stiffness = ArmJointOptions(ArmJoint::kElbowPitch).spring_nm_per_rad;
  for (double torque : {-2.0, -5.0, -10.0}) {
    world.SetArmTorque(Arm::kLeft, ArmJoint::kElbowPitch, torque);
    world.Step(1000);
    const ArmJointState joint = world.arm_joint(Arm::kLeft, ArmJoint::kElbowPitch);
    EXPECT_NEAR(joint.desired_torque_nm, torque, 1e-9);
    EXPECT_NEAR(joint.deflection_rad * stiffness, torque, 0.02 * std::abs(torque))
        << "commanded " << torque << " N m";
  }
}

TEST(ArmControlTest, ReachesAPointAboveTheTable) {
  SimWorld world(EmptyTable());
  const Eigen::Vector3d target(0.4, 0.25, 0.85);
  const auto q = world.SolveArmReach(Arm::kLeft, target);
  for (int j = 0; j < kArmJointCount; ++j) world.SetArmPosition(Arm::kLeft, static_cast<ArmJoint>(j), q[j]);
  world.Step(2500);
  EXPECT_LT((world.hand_position(Arm::kLeft) - target).norm(), 0.02)
      << world.hand_position(Arm::kLeft).transpose();
}

TEST(RobotCommandTest, BadCommandsAreRefusedAndChangeNothing) {
  SimWorld world(EmptyTable());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  auto message = [](const std::function<void()>& command) {
    try {
      command();
    } catch (const RobotCommandError& error) {
      return std::string(error.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_EQ(message([&] { world.SetHeadPosition(HeadJoint::kNeckTilt, 2.0); }),
            "head neck_tilt position: 2 rad is outside [-0.698132, 0.698132] rad; nothing was changed");
  EXPECT_EQ(message([&] { world.SetHeadVelocity(HeadJoint::kLeftEyePan, nan); }),
            "head left_eye_pan velocity: nan rad/s is outside [-15.708, 15.708] rad/s; nothing was changed");
  EXPECT_EQ(message([&] { world.SetArmTorque(Arm::kRight, ArmJoint::kElbowPitch, 1e9); }),
            "right arm elbow_pitch torque: 1e+09 N m is outside [-12, 12] N m; nothing was changed");
  EXPECT_EQ(message([&] { world.SetArmPosition(Arm::kLeft, ArmJoint::kWristYaw, -INFINITY); }),
            "left arm wrist_yaw position: -inf rad is outside [-1.5708, 1.5708] rad; nothing was changed");
  world.Step(500);
  EXPECT_NEAR(world.head_joint(HeadJoint::kNeckTilt).setpoint_rad, 0.6, 1e-9) << "still holding";
}

TEST(RobotCommandTest, TorqueAndJointLimitsHoldWhateverIsCommanded) {
  SimWorld world(EmptyTable());
  // Everything to its extremes at once, then reversed.
  for (double sign : {1.0, -1.0}) {
    for (int j = 0; j < kArmJointCount; ++j) {
      const auto& p = ArmJointOptions(static_cast<ArmJoint>(j));
      world.SetArmPosition(Arm::kRight, static_cast<ArmJoint>(j), sign > 0 ? p.max_rad : p.min_rad);
    }
    for (int step = 0; step < 1500; step += 10) {
      world.Step(10);
      for (int j = 0; j < kArmJointCount; ++j) {
        const auto& p = ArmJointOptions(static_cast<ArmJoint>(j));
        const ArmJointState joint = world.arm_joint(Arm::kRight, static_cast<ArmJoint>(j));
        ASSERT_LE(std::abs(joint.torque_nm), p.max_torque_nm + 1e-9) << ArmJointName(static_cast<ArmJoint>(j));
        ASSERT_GE(joint.q_rad, p.min_rad - 0.05) << ArmJointName(static_cast<ArmJoint>(j));
        ASSERT_LE(joint.q_rad, p.max_rad + 0.05) << ArmJointName(static_cast<ArmJoint>(j));
      }
    }
  }
}


TEST(JointOptionsTest, TheRobotsJointsAreValidAndBadFieldsAreNamed) {
  std::string error;
  for (int j = 0; j < kHeadJointCount; ++j)
    EXPECT_TRUE(HeadJointOptions(static_cast<HeadJoint>(j)).IsValid(&error)) << error;
  for (int j = 0; j < kArmJointCount; ++j)
    EXPECT_TRUE(ArmJointOptions(static_cast<ArmJoint>(j)).IsValid(&error)) << error;

  JointServo::Options servo;
  EXPECT_TRUE(servo.IsValid(&error)) << error;
  servo.max_rad = -2;
  servo.max_torque_nm = 0;
  servo.kd = -0.1;
  EXPECT_FALSE(servo.IsValid(&error));
  EXPECT_EQ(error, "max_rad -2 is not finite and > min_rad -1; max_torque_nm 0 is not > 0; kd -0.1 is not >= 0");
  EXPECT_THROW(JointServo{servo}, std::invalid_argument);

  SeaJoint::Options sea;
  EXPECT_TRUE(sea.IsValid(&error)) << error;
  sea.spring_nm_per_rad = 0;
  sea.force_gain = std::numeric_limits<double>::quiet_NaN();
  sea.min_rad = 2;
  EXPECT_FALSE(sea.IsValid(&error));
  EXPECT_EQ(error, "spring_nm_per_rad 0 is not > 0; force_gain nan is not > 0; max_rad 1 is not finite and > min_rad 2");
  EXPECT_THROW(SeaJoint{sea}, std::invalid_argument);
}

}  // namespace
}  // namespace gazed::sim
