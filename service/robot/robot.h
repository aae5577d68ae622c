#pragma once

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "robot_sim/robot_model.h"
#include "robot_sim/sim_world.h"
#include "service/camera/frame_source.h"

namespace gazed {

/// The robot's own sensing at one moment: joint encoders, spring deflections, the gyro.
struct RobotState {
  double time_s = 0;  ///< robot clock: sim time for the simulator
  std::array<sim::HeadJointState, sim::kHeadJointCount> head{};
  std::array<std::array<sim::ArmJointState, sim::kArmJointCount>, 2> arms{};  ///< by sim::Arm
  Eigen::Vector3d gyro_rad_s = Eigen::Vector3d::Zero();  ///< head frame
};

/// A request the simulation clock cannot take now (stepping while it runs).
class SimStateError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Something the simulated world does not have (an object id).
class SimNotFound : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The simulation clock as clients see it.
struct SimClockReport {
  double sim_time_s = 0;
  uint64_t physics_steps = 0;
  double physics_step_s = 0.001;
  bool paused = false;
  std::string mode;             ///< as configured: realtime, fast, paused
  double real_time_factor = 0;  ///< sim seconds per wall second, last second
};

/// Lock-step control of a simulated robot's clock, as Gazebo's clock plugin offers.
/// Thread-safe.
class SimClock {
 public:
  virtual ~SimClock() = default;
  virtual SimClockReport Clock() const = 0;
  virtual SimClockReport Pause() = 0;
  virtual SimClockReport Resume() = 0;
  /// Advances `steps` physics steps and waits for them. @throws SimStateError if running,
  /// std::invalid_argument for steps outside [1, 100000].
  virtual SimClockReport Step(uint32_t steps) = 0;
  /// Puts the scene back as it was at t = 0, keeping the mode.
  virtual SimClockReport Reset() = 0;
  /// The simulated person's hand pokes `object_id` towards `direction_rad` (world, about
  /// z). @throws SimNotFound for an unknown object, std::invalid_argument for a
  /// non-finite direction, SimStateError without a person or while the hand is busy.
  virtual SimClockReport PersonPoke(const std::string& object_id, double direction_rad) = 0;
  /// Moves a scene object by hand to `xy_W` on the table, or with none takes it away
  /// (sim::SimWorld::Place). @throws SimNotFound for an unknown object,
  /// std::invalid_argument for a place off the table, SimStateError for one another object
  /// stands on.
  virtual SimClockReport PlaceObject(const std::string& object_id, const std::optional<Eigen::Vector2d>& xy_W) = 0;
};

/// The robot as the service sees it: a head with a camera in each eye and a gyro, and two
/// series-elastic arms (thesis ch. 2). The service talks to the robot only through this:
/// SimRobot is the in-process simulator, DdsRobot a robot in another process or on another
/// host (robot-sim, or real hardware behind the same topics).
/// Thread-safe.
class Robot {
 public:
  virtual ~Robot() = default;

  /// What the robot is, for status: "sim:<scene file>".
  virtual std::string description() const = 0;

  /// The frames of one eye's camera; call once per eye.
  virtual std::unique_ptr<FrameSource> EyeSource(sim::Eye eye) = 0;

  /// Joint commands. @throws sim::RobotCommandError for NaN or out-of-range values,
  /// naming the joint and the range; nothing is changed then.
  virtual void SetHeadPosition(sim::HeadJoint joint, double q_rad) = 0;
  virtual void SetHeadVelocity(sim::HeadJoint joint, double v_rad_s) = 0;
  virtual void SetArmPosition(sim::Arm arm, sim::ArmJoint joint, double q_rad) = 0;
  virtual void SetArmTorque(sim::Arm arm, sim::ArmJoint joint, double torque_nm) = 0;

  virtual RobotState State() const = 0;

  /// Head joint position references, by sim::HeadJoint.
  using HeadPositions = std::array<double, sim::kHeadJointCount>;
  /// A head controller: called at every control tick with the state, returns the head's
  /// position references, or nullopt to leave the head as it is. It runs on the robot's
  /// control thread and must not call back into the Robot, nor wait on a lock that
  /// perception holds for long (DESIGN.md, "the stage contract").
  using HeadControl = std::function<std::optional<HeadPositions>(const RobotState&)>;
  /// Installs `control` (empty: none), replacing any earlier one. The simulator runs it
  /// at every physics step (1 kHz of sim time, so lock-step and fast modes keep it);
  /// a robot over DDS at 200 Hz of wall time. A reference outside a joint's
  /// range is clamped to it; a NaN is ignored.
  virtual void SetHeadControl(HeadControl control) = 0;

  /// Arm joint position references, by sim::Arm, then sim::ArmJoint.
  using ArmPositions = std::array<std::array<double, sim::kArmJointCount>, 2>;
  /// An arm controller, as HeadControl is for the head: called at every control tick,
  /// returns both arms' position references (a NaN leaves that joint's reference as it
  /// was), or nullopt to leave the arms as they are. The same rules hold: it runs on the
  /// robot's control thread, must not call back into the Robot nor wait on perception.
  using ArmControl = std::function<std::optional<ArmPositions>(const RobotState&)>;
  /// Installs `control` (empty: none), replacing any earlier one, at the rate of
  /// SetHeadControl's; once it returns, the old one is not called again. A reference
  /// outside a joint's range is clamped to it.
  virtual void SetArmControl(ArmControl control) = 0;

  /// The clock of a simulated robot; nullptr for one that runs in real time only.
  virtual SimClock* sim_clock() = 0;
};

}  // namespace gazed
