#include "robot_sim/joint_servo.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/option_checks.h"

namespace gazed::sim {

bool JointServo::Options::IsValid(std::string* error) const {
  OptionChecks check;
  check.Finite("min_rad", min_rad);
  check.Require(max_rad > min_rad && std::isfinite(max_rad), "max_rad", max_rad,
                "finite and > min_rad " + OptionChecks::Text(min_rad));
  check.Positive("max_velocity_rad_s", max_velocity_rad_s);
  check.Positive("max_acceleration_rad_s2", max_acceleration_rad_s2);
  check.Positive("max_torque_nm", max_torque_nm);
  check.Positive("kp", kp);
  check.AtLeast("kd", kd, 0);
  return check.Done(error);
}

JointServo::JointServo(const Options& options) : options_(options) {
  if (std::string error; !options.IsValid(&error)) throw std::invalid_argument("joint servo options: " + error);
}

void JointServo::SetPositionTarget(double q_rad) {
  velocity_mode_ = false;
  target_ = std::clamp(q_rad, options_.min_rad, options_.max_rad);
}

void JointServo::SetVelocityTarget(double v_rad_s) {
  velocity_mode_ = true;
  velocity_ = std::clamp(v_rad_s, -options_.max_velocity_rad_s, options_.max_velocity_rad_s);
}

void JointServo::Reset(double q_rad) {
  velocity_mode_ = false;
  setpoint_ = target_ = std::clamp(q_rad, options_.min_rad, options_.max_rad);
  setpoint_velocity_ = 0;
}

double JointServo::Step(double dt_s, double q_rad, double qdot_rad_s, double gravity_nm) {
  const double a = options_.max_acceleration_rad_s2;
  double wanted = velocity_;
  if (!velocity_mode_) {
    // The fastest speed from which the setpoint can still stop at the target.
    const double error = target_ - setpoint_;
    wanted = std::copysign(std::min(options_.max_velocity_rad_s, std::sqrt(2 * a * std::abs(error))), error);
    if (std::abs(error) < a * dt_s * dt_s) wanted = error / dt_s;  // arrive exactly
  }
  const double velocity = std::clamp(wanted, setpoint_velocity_ - a * dt_s, setpoint_velocity_ + a * dt_s);
  const double previous = setpoint_;
  setpoint_ = std::clamp(setpoint_ + velocity * dt_s, options_.min_rad, options_.max_rad);
  setpoint_velocity_ = (setpoint_ - previous) / dt_s;  // zero once at a limit
  const double setpoint_velocity = setpoint_velocity_;
  const double torque =
      options_.kp * (setpoint_ - q_rad) + options_.kd * (setpoint_velocity - qdot_rad_s) - gravity_nm;
  return std::clamp(torque, -options_.max_torque_nm, options_.max_torque_nm);
}

}  // namespace gazed::sim
