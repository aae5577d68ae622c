#pragma once

#include <string>
#include <vector>

#include "gaze_msgs/msg/JointCommand.h"
#include "gaze_msgs/msg/RobotState.h"
#include "service/robot/robot.h"

namespace gazed {

/// How a robot's state and commands travel over DDS (rt/robot/state, rt/robot/joint_command).

/// Every joint's name, in RobotState message order: "head/neck_pan" ... "head/right_eye_pan",
/// "left_arm/shoulder_pitch" ... "right_arm/wrist_pitch".
const std::vector<std::string>& RobotJointNames();

gaze_msgs::msg::RobotState ToRobotStateMessage(const RobotState& state);
/// @throws std::invalid_argument if the message does not hold every joint in order.
RobotState FromRobotStateMessage(const gaze_msgs::msg::RobotState& message);

/// Joint command modes of gaze_msgs/JointCommand.
enum class CommandMode : uint8_t { kPosition = 0, kVelocity = 1, kTorque = 2 };

gaze_msgs::msg::JointCommand MakeJointCommand(const std::string& joint, CommandMode mode, double value);
/// Carries out `command` on `robot`. @throws sim::RobotCommandError for an unknown joint,
/// a mode the joint does not take, or a value out of range.
void ApplyJointCommand(const gaze_msgs::msg::JointCommand& command, Robot& robot);
/// Checks `command` as ApplyJointCommand would, without a robot. @throws the same.
void CheckJointCommand(const gaze_msgs::msg::JointCommand& command);

}  // namespace gazed
