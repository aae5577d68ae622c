#include "joint_servo.h"

#include <algorithm>
#include <cassert>

namespace gazed::sim {

JointServo::JointServo(const Params& params) : params_(params) {
  assert(params.min_rad < params.max_rad && params.max_velocity_rad_s > 0 &&
         params.max_torque_nm > 0);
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
}

double JointServo::Step(double dt_s, double q_rad, double qdot_rad_s, double gravity_nm) {
  const double max_step = params_.max_velocity_rad_s * dt_s;
  const double step = velocity_mode_ ? velocity_ * dt_s
                                     : std::clamp(target_ - setpoint_, -max_step, max_step);
  setpoint_ = std::clamp(setpoint_ + step, params_.min_rad, params_.max_rad);
  const double setpoint_velocity = step / dt_s;
  const double torque =
      params_.kp * (setpoint_ - q_rad) + params_.kd * (setpoint_velocity - qdot_rad_s) - gravity_nm;
  return std::clamp(torque, -params_.max_torque_nm, params_.max_torque_nm);
}

}  // namespace gazed::sim
