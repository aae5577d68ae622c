#include "robot_sim/sea_joint.h"

#include <algorithm>
#include <cassert>

namespace gazed::sim {

SeaJoint::SeaJoint(const Params& params) : params_(params) {
  assert(params.spring_nm_per_rad > 0 && params.max_torque_nm > 0 && params.min_rad < params.max_rad);
}

void SeaJoint::SetPositionTarget(double q_rad) {
  torque_mode_ = false;
  target_ = std::clamp(q_rad, params_.min_rad, params_.max_rad);
}

void SeaJoint::SetTorqueTarget(double torque_nm) {
  torque_mode_ = true;
  torque_target_ = std::clamp(torque_nm, -params_.max_torque_nm, params_.max_torque_nm);
}

void SeaJoint::Reset(double q_rad) {
  torque_mode_ = false;
  target_ = std::clamp(q_rad, params_.min_rad, params_.max_rad);
  motor_ = q_rad;
  motor_velocity_ = deflection_ = desired_torque_ = 0;
}

double SeaJoint::Step(double dt_s, double q_rad, double qdot_rad_s, double gravity_nm) {
  const double limit = params_.max_torque_nm;
  // Outer loop: joint angle error to desired spring torque, gravity cancelled.
  const double outer = params_.kp * (target_ - q_rad) - params_.kd * qdot_rad_s - gravity_nm;
  desired_torque_ = std::clamp(torque_mode_ ? torque_target_ : outer, -limit, limit);
  // Inner loop: motor speed proportional to the deflection error, at most its top speed.
  const double desired_deflection = desired_torque_ / params_.spring_nm_per_rad;
  deflection_ = motor_ - q_rad;
  motor_velocity_ = std::clamp(params_.force_gain * (desired_deflection - deflection_),
                               -params_.motor_max_velocity, params_.motor_max_velocity);
  motor_ += motor_velocity_ * dt_s;
  deflection_ = motor_ - q_rad;
  const double spring = params_.spring_nm_per_rad * deflection_ +
                        params_.spring_damping * (motor_velocity_ - qdot_rad_s);
  // A shock (a strike on the table) can wind the spring past the limit: the actuator's
  // slip clutch holds the torque at the limit instead.
  return std::clamp(spring, -limit, limit);
}

}  // namespace gazed::sim
