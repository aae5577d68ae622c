#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "gaze_msgs/msg/JointCommandPubSubTypes.h"
#include "gaze_msgs/msg/RobotStatePubSubTypes.h"
#include "service/dds/dds_endpoint.h"
#include "service/robot/robot.h"
#include "service/robot/robot_messages.h"

namespace gazed {

/// A robot in another process or on another host, served over DDS (by robot-sim, or a
/// real robot speaking the same topics: see topics.h). Commands are checked here against
/// the robot model's limits before they are sent. Thread-safe.
class DdsRobot final : public Robot {
 public:
  /// Joins the robot on `dds` (which must outlive this) and waits up to `wait_s` for its
  /// first state. @throws std::runtime_error if none arrives, saying what to start.
  /// `eye_size` is what the robot's eyes produce (camera.width x camera.height on both sides).
  DdsRobot(DdsParticipant& dds, double wait_s, cv::Size eye_size);

  std::string description() const override { return description_; }
  std::unique_ptr<FrameSource> EyeSource(sim::Eye eye) override;
  void SetHeadPosition(sim::HeadJoint joint, double q_rad) override;
  void SetHeadVelocity(sim::HeadJoint joint, double v_rad_s) override;
  void SetArmPosition(sim::Arm arm, sim::ArmJoint joint, double q_rad) override;
  void SetArmTorque(sim::Arm arm, sim::ArmJoint joint, double torque_nm) override;
  /// The latest state the robot published.
  RobotState State() const override;
  /// Runs `control` at 200 Hz of wall time on the robot's control thread, sending what it
  /// returns as position commands.
  void SetHeadControl(HeadControl control) override;
  /// Runs beside the head's control, on the same thread and tick.
  void SetArmControl(ArmControl control) override;
  /// Not offered over DDS: the remote robot keeps its own clock.
  SimClock* sim_clock() override { return nullptr; }

 private:
  void Send(const std::string& joint, CommandMode mode, double value);
  /// One control tick: both controls, their references sent.
  void Tick();
  /// Sends a reference, counting (and now and then logging) what DDS refuses.
  void SendReference(const std::string& joint, double q_rad);

  DdsParticipant& dds_;
  std::string description_;
  cv::Size eye_size_;
  mutable std::mutex mutex_;
  mutable TypedReader<gaze_msgs::msg::RobotStatePubSubType> state_reader_;
  TypedWriter<gaze_msgs::msg::JointCommandPubSubType> command_writer_;
  mutable RobotState latest_;
  std::mutex control_mutex_;  // held through a tick: a control replaced is not called again
  HeadControl head_control_;
  ArmControl arm_control_;
  uint64_t refused_ = 0;          // control thread only
  std::jthread control_thread_;  // last: stopped before the rest goes
};

}  // namespace gazed
