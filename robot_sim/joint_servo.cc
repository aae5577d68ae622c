#include "robot_sim/joint_servo.h"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace gazed::sim {

JointServo::JointServo(const Params& params) : params_(params) {
  assert(params.min_rad < params.max_rad && params.max_velocity_rad_s > 0 &&
         params.max_acceleration_rad_s2 > 0 && params.max_torque_nm > 0);
}

void JointServo::SetPositionTarget(double q_rad) {
  velocity_mode_ = false;
  target_ = std::clamp(q_rad, params_.min_rad, params_.max_rad);
}

void JointServo::SetVelocityTarget(double v_rad_s) {
  velocity_mode_ = true;
  velocity_ = std::clamp(v_rad_s, -params_.max_velocity_rad_s, params_.max_velocity_rad_s);
}

void JointServo::Reset(double q_rad) {
  velocity_mode_ = false;
  setpoint_ = target_ = std::clamp(q_rad, params_.min_rad, params_.max_rad);
  setpoint_velocity_ = 0;
}

double JointServo::Step(double dt_s, double q_rad, double qdot_rad_s, double gravity_nm) {
  const double a = params_.max_acceleration_rad_s2;
  double wanted = velocity_;
  if (!velocity_mode_) {
    // The fastest speed from which the setpoint can still stop at the target.
    const double error = target_ - setpoint_;
    wanted = std::copysign(std::min(params_.max_velocity_rad_s, std::sqrt(2 * a * std::abs(error))), error);
    if (std::abs(error) < a * dt_s * dt_s) wanted = error / dt_s;  // arrive exactly
  }
  const double velocity = std::clamp(wanted, setpoint_velocity_ - a * dt_s, setpoint_velocity_ + a * dt_s);
  const double previous = setpoint_;
  setpoint_ = std::clamp(setpoint_ + velocity * dt_s, params_.min_rad, params_.max_rad);
  setpoint_velocity_ = (setpoint_ - previous) / dt_s;  // zero once at a limit
  const double setpoint_velocity = setpoint_velocity_;
  const double torque =
      params_.kp * (setpoint_ - q_rad) + params_.kd * (setpoint_velocity - qdot_rad_s) - gravity_nm;
  return std::clamp(torque, -params_.max_torque_nm, params_.max_torque_nm);
}

}  // namespace gazed::sim
