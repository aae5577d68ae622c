#include "robot_sim/sea_joint.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/option_checks.h"

namespace gazed::sim {

bool SeaJoint::Options::IsValid(std::string* error) const {
  OptionChecks check;
  check.Positive("spring_nm_per_rad", spring_nm_per_rad);
  check.AtLeast("spring_damping", spring_damping, 0);
  check.Positive("motor_max_velocity", motor_max_velocity);
  check.Positive("force_gain", force_gain);
  check.Positive("kp", kp);
  check.AtLeast("kd", kd, 0);
  check.Positive("max_torque_nm", max_torque_nm);
  check.Finite("min_rad", min_rad);
  check.Require(max_rad > min_rad && std::isfinite(max_rad), "max_rad", max_rad,
                "finite and > min_rad " + OptionChecks::Text(min_rad));
  return check.Done(error);
}

SeaJoint::SeaJoint(const Options& options) : options_(options) {
  if (std::string error; !options.IsValid(&error)) throw std::invalid_argument("SEA joint options: " + error);
}

void SeaJoint::SetPositionTarget(double q_rad) {
  torque_mode_ = false;
  target_ = std::clamp(q_rad, options_.min_rad, options_.max_rad);
}

void SeaJoint::SetTorqueTarget(double torque_nm) {
  torque_mode_ = true;
  torque_target_ = std::clamp(torque_nm, -options_.max_torque_nm, options_.max_torque_nm);
}

void SeaJoint::Reset(double q_rad) {
  torque_mode_ = false;
  target_ = std::clamp(q_rad, options_.min_rad, options_.max_rad);
  motor_ = q_rad;
  motor_velocity_ = deflection_ = desired_torque_ = 0;
}

double SeaJoint::Step(double dt_s, double q_rad, double qdot_rad_s, double gravity_nm) {
  const double limit = options_.max_torque_nm;
  // Outer loop: joint angle error to desired spring torque, gravity cancelled.
  const double outer = options_.kp * (target_ - q_rad) - options_.kd * qdot_rad_s - gravity_nm;
  desired_torque_ = std::clamp(torque_mode_ ? torque_target_ : outer, -limit, limit);
  // Inner loop: motor speed proportional to the deflection error, at most its top speed.
  const double desired_deflection = desired_torque_ / options_.spring_nm_per_rad;
  deflection_ = motor_ - q_rad;
  motor_velocity_ = std::clamp(options_.force_gain * (desired_deflection - deflection_),
                               -options_.motor_max_velocity, options_.motor_max_velocity);
  motor_ += motor_velocity_ * dt_s;
  deflection_ = motor_ - q_rad;
  const double spring = options_.spring_nm_per_rad * deflection_ +
                        options_.spring_damping * (motor_velocity_ - qdot_rad_s);
  // A shock (a strike on the table) can wind the spring past the limit: the actuator's
  // slip clutch holds the torque at the limit instead.
  return std::clamp(spring, -limit, limit);
}

}  // namespace gazed::sim
