#include "robot_sim/robot_model.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/units.h"

namespace gazed::sim {
namespace {

// PD gains come from each joint's inertia for the bandwidth it should have.
JointServo::Options Servo(double limit_deg, double velocity_deg_s, double torque_nm, double inertia,
                         double bandwidth_hz) {
  const double omega = 2 * M_PI * bandwidth_hz;
  // Full speed after two thirds of a bandwidth period (eyes ~35 ms, neck ~170 ms), so
  // the PD loop can follow the profile without overshoot.
  return {-Rad(limit_deg), Rad(limit_deg), Rad(velocity_deg_s),
          Rad(velocity_deg_s) * bandwidth_hz * 1.5, torque_nm, inertia * omega * omega,
          2 * 0.9 * inertia * omega};
}

SeaJoint::Options Sea(double min_deg, double max_deg, double stiffness, double torque_nm, double kp,
                     double kd) {
  SeaJoint::Options options;
  options.min_rad = Rad(min_deg);
  options.max_rad = Rad(max_deg);
  options.spring_nm_per_rad = stiffness;
  options.max_torque_nm = torque_nm;
  options.kp = kp;
  options.kd = kd;
  return options;
}

void CheckCommand(const std::string& what, double value, double min, double max, const char* unit) {
  if (std::isfinite(value) && value >= min && value <= max) return;
  std::ostringstream message;
  message << what << ": " << value << " " << unit << " is outside [" << min << ", " << max << "] "
          << unit << "; nothing was changed";
  throw RobotCommandError(message.str());
}

}  // namespace

void CheckHeadPosition(HeadJoint joint, double q_rad) {
  const auto& p = HeadJointOptions(joint);
  CheckCommand(std::string("head ") + HeadJointName(joint) + " position", q_rad, p.min_rad, p.max_rad, "rad");
}

double ClampHeadPosition(HeadJoint joint, double q_rad) {
  const auto& p = HeadJointOptions(joint);
  return std::clamp(q_rad, p.min_rad, p.max_rad);
}

void CheckHeadVelocity(HeadJoint joint, double v_rad_s) {
  const double limit = HeadJointOptions(joint).max_velocity_rad_s;
  CheckCommand(std::string("head ") + HeadJointName(joint) + " velocity", v_rad_s, -limit, limit, "rad/s");
}

void CheckArmPosition(Arm arm, ArmJoint joint, double q_rad) {
  const auto& p = ArmJointOptions(joint);
  CheckCommand(std::string(ArmName(arm)) + " arm " + ArmJointName(joint) + " position", q_rad,
               p.min_rad, p.max_rad, "rad");
}

double ClampArmPosition(ArmJoint joint, double q_rad) {
  const auto& p = ArmJointOptions(joint);
  return std::clamp(q_rad, p.min_rad, p.max_rad);
}

void CheckArmTorque(Arm arm, ArmJoint joint, double torque_nm) {
  const double limit = ArmJointOptions(joint).max_torque_nm;
  CheckCommand(std::string(ArmName(arm)) + " arm " + ArmJointName(joint) + " torque", torque_nm,
               -limit, limit, "N m");
}

const char* HeadJointName(HeadJoint joint) {
  static constexpr const char* kNames[] = {"neck_pan", "neck_tilt", "head_tilt", "head_roll",
                                           "eye_tilt", "left_eye_pan", "right_eye_pan"};
  return kNames[static_cast<int>(joint)];
}

const char* ArmJointName(ArmJoint joint) {
  static constexpr const char* kNames[] = {"shoulder_pitch", "shoulder_roll", "elbow_yaw",
                                           "elbow_pitch", "wrist_yaw", "wrist_pitch"};
  return kNames[static_cast<int>(joint)];
}

const char* ArmName(Arm arm) { return arm == Arm::kLeft ? "left" : "right"; }

const JointServo::Options& HeadJointOptions(HeadJoint joint) {
  // limit, speed, torque, inertia about the axis (kg m^2, from the bodies it moves), bandwidth
  static const JointServo::Options kOptions[] = {
      Servo(90, 120, 12, 0.045, 4),     // neck pan: the whole head
      Servo(40, 100, 15, 0.060, 4),     // neck tilt
      Servo(30, 150, 8, 0.030, 6),      // head tilt
      Servo(25, 150, 8, 0.020, 6),      // head roll
      Servo(40, 600, 0.5, 6e-5, 18),    // eye tilt: both eyes
      Servo(45, 900, 0.3, 2.5e-5, 20),  // left eye pan
      Servo(45, 900, 0.3, 2.5e-5, 20),  // right eye pan
  };
  return kOptions[static_cast<int>(joint)];
}

const SeaJoint::Options& ArmJointOptions(ArmJoint joint) {
  // min, max, spring stiffness, torque limit, outer-loop kp, kd
  static const SeaJoint::Options kOptions[] = {
      Sea(-60, 150, 80, 20, 60, 6),   // shoulder pitch: positive raises the arm forward
      Sea(-30, 90, 80, 20, 60, 6),    // shoulder roll: positive swings it out sideways
      Sea(-90, 90, 40, 8, 25, 2),     // elbow yaw: twist of the upper arm
      Sea(-5, 140, 50, 12, 35, 3),    // elbow pitch: positive bends forward
      Sea(-90, 90, 20, 4, 10, 0.8),   // wrist yaw: twist of the forearm
      Sea(-90, 90, 20, 4, 10, 0.8),   // wrist pitch: the flipper
  };
  return kOptions[static_cast<int>(joint)];
}

}  // namespace gazed::sim
