// The simulated robot through the Robot interface the service uses.
#include "sim_robot.h"

#include <cstdlib>
#include <limits>

#include <gtest/gtest.h>

namespace gazed {
namespace {

class SimRobotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    setenv("MESA_SHADER_CACHE_DIR", GAZED_MESA_SHADER_CACHE_DIR, 0);
    robot_ = std::make_unique<SimRobot>(SimRobot::Options{GAZED_SCENE_DIR "/four_objects.json", "paused"});
  }
  std::unique_ptr<SimRobot> robot_;
};

TEST_F(SimRobotTest, CommandsMoveTheJointsInLockStep) {
  Robot& robot = *robot_;
  ASSERT_NE(robot.sim_clock(), nullptr);
  robot.SetHeadPosition(sim::HeadJoint::kNeckPan, 0.3);
  robot.SetArmPosition(sim::Arm::kRight, sim::ArmJoint::kShoulderPitch, 0.5);
  auto left = robot.EyeSource(sim::Eye::kLeft), right = robot.EyeSource(sim::Eye::kRight);
  std::jthread consumer([&] {  // the sim waits for frames to be taken in lock-step
    std::stop_source never;
    for (int i = 0; i < 60; ++i) {
      ASSERT_TRUE(left->Next(never.get_token()).has_value());
      ASSERT_TRUE(right->Next(never.get_token()).has_value());
    }
  });
  const SimClockReport clock = robot.sim_clock()->Step(2000);
  consumer.join();
  EXPECT_NEAR(clock.sim_time_s, 2.0, 1e-9);
  const RobotState state = robot.State();
  EXPECT_NEAR(state.time_s, 2.0, 1e-9);
  EXPECT_NEAR(state.head[static_cast<int>(sim::HeadJoint::kNeckPan)].q_rad, 0.3, 0.01);
  EXPECT_NEAR(state.arms[1][static_cast<int>(sim::ArmJoint::kShoulderPitch)].q_rad, 0.5, 0.05);
  EXPECT_NEAR(state.gyro_rad_s.norm(), 0, 0.05) << "the head has stopped";
}

TEST_F(SimRobotTest, BadRequestsAreRefused) {
  Robot& robot = *robot_;
  EXPECT_THROW(robot.SetHeadVelocity(sim::HeadJoint::kEyeTilt, std::numeric_limits<double>::quiet_NaN()),
               sim::RobotCommandError);
  EXPECT_THROW(robot.SetArmTorque(sim::Arm::kLeft, sim::ArmJoint::kWristPitch, 100), sim::RobotCommandError);
  EXPECT_THROW(robot.sim_clock()->Step(0), std::invalid_argument);
  EXPECT_THROW(robot.sim_clock()->Step(100001), std::invalid_argument);
  robot.sim_clock()->Resume();
  EXPECT_THROW(robot.sim_clock()->Step(1), SimStateError);
  const SimClockReport paused = robot.sim_clock()->Pause();
  EXPECT_TRUE(paused.paused);
  EXPECT_EQ(robot.sim_clock()->Reset().physics_steps, 0u);
}

}  // namespace
}  // namespace gazed
