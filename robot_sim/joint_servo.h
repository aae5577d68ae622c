#pragma once

#include <string>

namespace gazed::sim {

/// Position and velocity control of one head joint (thesis 2.1.2: the head's motors allow
/// both). A setpoint moves toward the target on a trapezoidal profile (velocity and
/// acceleration limits, so it stops without overshoot) and never leaves the joint limits;
/// a PD law with a torque limit and gravity feed-forward drives the joint to the setpoint.
/// Pure computation: the caller measures the joint and applies the torque.
class JointServo {
 public:
  struct Options {
    double min_rad = -1, max_rad = 1;  ///< joint limits, finite, min_rad < max_rad
    double max_velocity_rad_s = 1;     ///< setpoint speed limit, > 0
    double max_acceleration_rad_s2 = 8;  ///< setpoint acceleration limit, > 0
    double max_torque_nm = 1;          ///< |torque| never exceeds this, > 0
    double kp = 1, kd = 0.1;           ///< N m / rad, > 0; N m s / rad, >= 0

    /// True if every field is in range; else false naming each offending field, its value
    /// and its range in `error` (if not null).
    bool IsValid(std::string* error) const;
  };

  /// @throws std::invalid_argument if !options.IsValid().
  explicit JointServo(const Options& options);

  /// Moves toward `q_rad` at the velocity limit. @pre min_rad <= q_rad <= max_rad
  /// (callers validate: see RobotCommandError).
  void SetPositionTarget(double q_rad);
  /// Moves at `v_rad_s` until a limit. @pre |v_rad_s| <= max_velocity_rad_s.
  void SetVelocityTarget(double v_rad_s);
  /// Holds the joint where it is now.
  void Reset(double q_rad);

  /// One control period of `dt_s`: advances the setpoint and returns the joint torque for
  /// the measured angle and velocity. `gravity_nm`, the torque gravity puts on the joint,
  /// is cancelled by feed-forward.
  double Step(double dt_s, double q_rad, double qdot_rad_s, double gravity_nm = 0);

  double setpoint() const { return setpoint_; }
  const Options& options() const { return options_; }

 private:
  Options options_;
  bool velocity_mode_ = false;
  double target_ = 0, velocity_ = 0, setpoint_ = 0, setpoint_velocity_ = 0;
};

}  // namespace gazed::sim
