#pragma once

#include <string>

namespace gazed::sim {

/// One series-elastic actuator (thesis 2.1.1, figure 2-3): a motor drives the joint
/// through a torsional spring. Two nested loops: the inner one drives the motor until the
/// spring deflection gives the desired torque (force control); the outer one sets that
/// torque to reach a joint angle, with a gravity-compensating feed-forward term.
/// Pure computation: the caller measures the joint and applies the returned torque.
class SeaJoint {
 public:
  struct Options {
    double spring_nm_per_rad = 40;      ///< torsional spring stiffness, > 0
    double spring_damping = 0.2;        ///< N m s / rad, in parallel with the spring, >= 0
    double motor_max_velocity = 6;      ///< rad/s, > 0
    double force_gain = 150;            ///< 1/s: inner loop, deflection error to motor speed, > 0
    double kp = 30, kd = 3;             ///< outer loop, N m / rad (> 0) and N m s / rad (>= 0)
    double max_torque_nm = 8;           ///< |applied torque| never exceeds this, > 0
    double min_rad = -1, max_rad = 1;   ///< joint limits for targets, finite, min_rad < max_rad

    /// True if every field is in range; else false naming each offending field, its value
    /// and its range in `error` (if not null).
    bool IsValid(std::string* error) const;
  };

  /// @throws std::invalid_argument if !options.IsValid().
  explicit SeaJoint(const Options& options);

  /// Position mode: the outer loop drives the joint to `q_rad`. @pre within the limits.
  void SetPositionTarget(double q_rad);
  /// Force mode: the inner loop alone holds `torque_nm` on the joint.
  /// @pre |torque_nm| <= max_torque_nm.
  void SetTorqueTarget(double torque_nm);
  /// Motor at the joint angle, spring relaxed, holding position.
  void Reset(double q_rad);

  /// One control period of `dt_s`. `gravity_nm` is the torque gravity puts on the joint
  /// (the outer loop cancels it). Returns the spring torque on the joint.
  double Step(double dt_s, double q_rad, double qdot_rad_s, double gravity_nm);

  double motor_angle() const { return motor_; }
  double deflection() const { return deflection_; }
  /// The torque the inner loop is asked for (after the torque limit).
  double desired_torque() const { return desired_torque_; }
  double target() const { return target_; }
  const Options& options() const { return options_; }

 private:
  Options options_;
  bool torque_mode_ = false;
  double target_ = 0, torque_target_ = 0;
  double motor_ = 0, motor_velocity_ = 0, deflection_ = 0, desired_torque_ = 0;
};

}  // namespace gazed::sim
