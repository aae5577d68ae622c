#include "service/robot/robot_messages.h"

#include <stdexcept>

#include "service/dds/dds_messages.h"

namespace gazed {
namespace {

constexpr const char* kArmPrefix[] = {"left_arm/", "right_arm/"};

// Finds a joint by name: a head joint (arm < 0) or an arm joint. False if unknown.
bool FindJoint(const std::string& name, int* arm, int* joint) {
  for (int j = 0; j < sim::kHeadJointCount; ++j) {
    if (name == std::string("head/") + sim::HeadJointName(static_cast<sim::HeadJoint>(j))) {
      *arm = -1;
      *joint = j;
      return true;
    }
  }
  for (int a = 0; a < 2; ++a) {
    for (int j = 0; j < sim::kArmJointCount; ++j) {
      if (name == kArmPrefix[a] + std::string(sim::ArmJointName(static_cast<sim::ArmJoint>(j)))) {
        *arm = a;
        *joint = j;
        return true;
      }
    }
  }
  return false;
}

// Validates `command` and, given a robot, carries it out.
void Dispatch(const gaze_msgs::msg::JointCommand& command, Robot* robot) {
  int arm = 0, joint = 0;
  if (!FindJoint(command.joint(), &arm, &joint)) {
    throw sim::RobotCommandError("unknown joint '" + command.joint() +
                                 "' (joints are head/neck_pan ... right_arm/wrist_pitch)");
  }
  const double value = command.value();
  const auto mode = static_cast<CommandMode>(command.mode());
  if (arm < 0) {
    const auto head = static_cast<sim::HeadJoint>(joint);
    if (mode == CommandMode::kPosition) {
      sim::CheckHeadPosition(head, value);
      if (robot != nullptr) robot->SetHeadPosition(head, value);
      return;
    }
    if (mode == CommandMode::kVelocity) {
      sim::CheckHeadVelocity(head, value);
      if (robot != nullptr) robot->SetHeadVelocity(head, value);
      return;
    }
  } else {
    const auto side = static_cast<sim::Arm>(arm);
    const auto arm_joint = static_cast<sim::ArmJoint>(joint);
    if (mode == CommandMode::kPosition) {
      sim::CheckArmPosition(side, arm_joint, value);
      if (robot != nullptr) robot->SetArmPosition(side, arm_joint, value);
      return;
    }
    if (mode == CommandMode::kTorque) {
      sim::CheckArmTorque(side, arm_joint, value);
      if (robot != nullptr) robot->SetArmTorque(side, arm_joint, value);
      return;
    }
  }
  throw sim::RobotCommandError(command.joint() + ": mode " + std::to_string(command.mode()) +
                               " is not one it takes (head: 0 position, 1 velocity; arms: 0 "
                               "position, 2 torque)");
}

}  // namespace

const std::vector<std::string>& RobotJointNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> all;
    for (int j = 0; j < sim::kHeadJointCount; ++j) {
      all.push_back(std::string("head/") + sim::HeadJointName(static_cast<sim::HeadJoint>(j)));
    }
    for (const char* prefix : kArmPrefix) {
      for (int j = 0; j < sim::kArmJointCount; ++j) {
        all.push_back(prefix + std::string(sim::ArmJointName(static_cast<sim::ArmJoint>(j))));
      }
    }
    return all;
  }();
  return names;
}

gaze_msgs::msg::RobotState ToRobotStateMessage(const RobotState& state) {
  gaze_msgs::msg::RobotState message;
  message.header().stamp(ToStamp(static_cast<int64_t>(state.time_s * 1e9)));
  message.name(RobotJointNames());
  for (const auto& joint : state.head) {
    message.position().push_back(joint.q_rad);
    message.velocity().push_back(joint.qdot_rad_s);
    message.effort().push_back(joint.torque_nm);
    message.deflection().push_back(0);
  }
  for (const auto& arm : state.arms) {
    for (const auto& joint : arm) {
      message.position().push_back(joint.q_rad);
      message.velocity().push_back(joint.qdot_rad_s);
      message.effort().push_back(joint.torque_nm);
      message.deflection().push_back(joint.deflection_rad);
    }
  }
  message.gyro_x(state.gyro_rad_s.x());
  message.gyro_y(state.gyro_rad_s.y());
  message.gyro_z(state.gyro_rad_s.z());
  return message;
}

RobotState FromRobotStateMessage(const gaze_msgs::msg::RobotState& message) {
  const size_t count = RobotJointNames().size();
  if (message.name() != RobotJointNames() || message.position().size() != count ||
      message.velocity().size() != count || message.effort().size() != count ||
      message.deflection().size() != count) {
    throw std::invalid_argument("robot state message does not hold the " + std::to_string(count) +
                                " joints in order");
  }
  RobotState state;
  state.time_s = static_cast<double>(FromStamp(message.header().stamp())) * 1e-9;
  size_t i = 0;
  for (auto& joint : state.head) {
    joint = {message.position()[i], message.velocity()[i], message.effort()[i], 0};
    ++i;
  }
  for (auto& arm : state.arms) {
    for (auto& joint : arm) {
      joint.q_rad = message.position()[i];
      joint.qdot_rad_s = message.velocity()[i];
      joint.torque_nm = message.effort()[i];
      joint.deflection_rad = message.deflection()[i];
      ++i;
    }
  }
  state.gyro_rad_s = {message.gyro_x(), message.gyro_y(), message.gyro_z()};
  return state;
}

gaze_msgs::msg::JointCommand MakeJointCommand(const std::string& joint, CommandMode mode, double value) {
  gaze_msgs::msg::JointCommand command;
  command.joint(joint);
  command.mode(static_cast<uint8_t>(mode));
  command.value(value);
  return command;
}

void ApplyJointCommand(const gaze_msgs::msg::JointCommand& command, Robot& robot) { Dispatch(command, &robot); }

void CheckJointCommand(const gaze_msgs::msg::JointCommand& command) { Dispatch(command, nullptr); }

}  // namespace gazed
