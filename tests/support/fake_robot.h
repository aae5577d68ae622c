#pragma once

#include <array>
#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>

#include "service/robot/robot.h"

namespace gazed::testing {

/// A robot for in-process tests of the stages: no physics, no rendering. The control tick
/// runs when the test says (Tick()), and each head joint goes exactly where the head
/// controller asks (a perfect servo); eye frames are the ones the test pushes. Thread-safe,
/// like every Robot.
class FakeRobot final : public Robot {
 public:
  std::string description() const override { return "fake"; }
  /// Next() returns the frames PushEyeFrame() gives that eye, blocking until there is one.
  std::unique_ptr<FrameSource> EyeSource(sim::Eye eye) override;
  void SetHeadPosition(sim::HeadJoint joint, double q_rad) override;
  void SetHeadVelocity(sim::HeadJoint joint, double v_rad_s) override;
  void SetArmPosition(sim::Arm arm, sim::ArmJoint joint, double q_rad) override;
  void SetArmTorque(sim::Arm arm, sim::ArmJoint joint, double torque_nm) override;
  RobotState State() const override;
  void SetHeadControl(HeadControl control) override;
  /// Arm joints, too, go exactly where the arm controller asks.
  void SetArmControl(ArmControl control) override;
  SimClock* sim_clock() override { return nullptr; }

  /// Runs `ticks` control ticks of 1 ms of robot time.
  void Tick(int ticks);
  void PushEyeFrame(sim::Eye eye, Frame frame);

 private:
  struct Shared {
    mutable std::mutex mutex;
    std::condition_variable_any pushed;
    RobotState state;
    HeadControl control;
    ArmControl arm_control;
    std::array<std::deque<Frame>, 2> frames;
  };
  std::shared_ptr<Shared> shared_ = std::make_shared<Shared>();
};

}  // namespace gazed::testing
