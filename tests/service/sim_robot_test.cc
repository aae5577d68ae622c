// The simulated robot through the Robot interface the service uses.
#include "service/robot/sim_robot.h"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <future>
#include <limits>
#include <thread>

#include <gtest/gtest.h>

namespace gazed {
namespace {

class SimRobotTest : public ::testing::Test {
 protected:
  void SetUp() override {
    setenv("MESA_SHADER_CACHE_DIR", GAZED_MESA_SHADER_CACHE_DIR, 0);
    robot_ = std::make_unique<SimRobot>(SimRobotOptions{GAZED_SCENE_DIR "/four_objects.json", SimMode::kPaused}, CameraOptions{});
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

TEST(SimRobotArmTest, ArmControlRunsEveryPhysicsStepUntilRemoved) {
  setenv("MESA_SHADER_CACHE_DIR", GAZED_MESA_SHADER_CACHE_DIR, 0);
  SimRobot robot(SimRobotOptions{GAZED_SCENE_DIR "/four_objects.json", SimMode::kPaused}, CameraOptions{});
  std::atomic<int> calls{0};
  robot.SetArmControl([&](const RobotState&) -> std::optional<Robot::ArmPositions> {
    ++calls;
    Robot::ArmPositions q;
    for (auto& arm : q) arm.fill(std::nan(""));  // NaN: left as it is
    q[static_cast<size_t>(sim::Arm::kLeft)][static_cast<size_t>(sim::ArmJoint::kShoulderPitch)] = 0.5;
    q[static_cast<size_t>(sim::Arm::kRight)][static_cast<size_t>(sim::ArmJoint::kElbowPitch)] = 9;  // clamped
    return q;
  });
  auto left = robot.EyeSource(sim::Eye::kLeft), right = robot.EyeSource(sim::Eye::kRight);
  std::jthread reader([&](const std::stop_token& stop) {  // lock-step waits for its frames to be taken
    while (left->Next(stop) && right->Next(stop)) {
    }
  });
  robot.sim_clock()->Step(1500);
  EXPECT_EQ(calls.load(), 1500);
  const RobotState state = robot.State();
  const auto& left_arm = state.arms[static_cast<size_t>(sim::Arm::kLeft)];
  const auto& right_arm = state.arms[static_cast<size_t>(sim::Arm::kRight)];
  EXPECT_NEAR(left_arm[static_cast<size_t>(sim::ArmJoint::kShoulderPitch)].q_rad, 0.5, 0.05);
  EXPECT_NEAR(left_arm[static_cast<size_t>(sim::ArmJoint::kElbowPitch)].q_rad, 0, 0.05) << "NaN kept its reference";
  EXPECT_NEAR(right_arm[static_cast<size_t>(sim::ArmJoint::kElbowPitch)].q_rad,
              sim::ArmJointOptions(sim::ArmJoint::kElbowPitch).max_rad, 0.1);
  robot.SetArmControl({});
  robot.sim_clock()->Step(10);
  EXPECT_EQ(calls.load(), 1500) << "a removed control is not called again";
  reader.request_stop();
}

TEST(SimRobotBehindRealTimeTest, StateAndFramesStillComeOut) {
  setenv("MESA_SHADER_CACHE_DIR", GAZED_MESA_SHADER_CACHE_DIR, 0);
  SimRobot robot(SimRobotOptions{GAZED_SCENE_DIR "/four_objects.json", SimMode::kRealtime}, CameraOptions{});
  // A head controller slower than the physics step keeps the simulation behind real time
  // for good, as a loaded machine does: the stepping loop never has to wait.
  robot.SetHeadControl([](const RobotState&) -> std::optional<Robot::HeadPositions> {
    std::this_thread::sleep_for(std::chrono::milliseconds(3));
    return std::nullopt;
  });
  // A bound on liveness, not on speed: with a lock held through the steps these never returned.
  constexpr auto kLiveness = std::chrono::seconds(30);
  auto eye = robot.EyeSource(sim::Eye::kLeft);
  auto frame = std::async(std::launch::async, [&] { return eye->Next(std::stop_source().get_token()); });
  ASSERT_EQ(frame.wait_for(kLiveness), std::future_status::ready) << "the eye's frames were shut out";
  ASSERT_TRUE(frame.get().has_value());
  // The state keeps coming out, and the simulation keeps stepping between reads.
  double last_s = -1;
  for (int i = 0; i < 5; ++i) {
    auto state = std::async(std::launch::async, [&] { return robot.State(); });
    ASSERT_EQ(state.wait_for(kLiveness), std::future_status::ready) << "State() was shut out";
    const double time_s = state.get().time_s;
    EXPECT_GT(time_s, last_s);
    last_s = time_s;
    // Frames queued before this read do not count: wait for one taken after it.
    std::optional<Frame> later;
    do later = eye->Next(std::stop_source().get_token());
    while (later && later->stamp_ns <= std::llround(time_s * 1e9));
    ASSERT_TRUE(later.has_value());
  }
  EXPECT_LT(robot.sim_clock()->Clock().real_time_factor, 0.9) << "the simulation was meant to run behind";
}

}  // namespace
}  // namespace gazed
