#pragma once

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "robot_sim/render/head_model.h"

#include "robot_sim/robot_model.h"
#include "robot_sim/scene.h"

namespace gazed::sim {

/// A request names no object of the scene; the message lists the ones it has.
class NoSuchObject : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};
/// A request the world cannot take as it is now (no person in the scene, the hand busy).
class NotNow : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// How the world is stepped.
struct SimOptions {
  double physics_step_s = 0.001;  ///< control and stepping period (1 kHz), > 0
  double accuracy = 1e-3;         ///< integrator relative accuracy, (0, 1)

  /// True if every field is in range; else false naming each offending field, its value
  /// and its range in `error` (if not null).
  bool IsValid(std::string* error) const;
};

/// Measured state of a head joint.
struct HeadJointState {
  double q_rad = 0, qdot_rad_s = 0, torque_nm = 0, setpoint_rad = 0;
};

/// Measured state of an arm joint's series-elastic actuator.
struct ArmJointState {
  double q_rad = 0, qdot_rad_s = 0;
  double motor_rad = 0, deflection_rad = 0;  ///< the spring: motor minus joint angle
  double torque_nm = 0;                      ///< applied through the spring
  double desired_torque_nm = 0;              ///< asked of the inner loop
};

/// Where an object really is. Simulator truth: for tests and scoring only, never for
/// perception.
struct ObjectTruth {
  std::string id;
  ObjectKind kind;
  Eigen::Isometry3d X_WorldObject;  ///< object frame: x = long axis (car, bottle)
  Eigen::Vector3d velocity_W;       ///< m/s of the object origin
};

/// Something the cameras draw: a simple shape fixed to a body of the world.
struct Visual {
  enum class Shape { kBox, kSphere, kCylinder, kEllipsoid };
  Shape shape = Shape::kBox;
  /// Box: edge lengths; sphere: diameter in x; cylinder: diameter in x, length in z;
  /// ellipsoid: its three diameters (textured with a face photo on +x).
  Eigen::Vector3d size{0.1, 0.1, 0.1};
  Eigen::Vector3f rgb{0.8f, 0.8f, 0.8f};
  std::string texture;   ///< image file, or empty
  uint16_t truth_id = 0; ///< its value in ground-truth id images, see kTableTruthId
  std::optional<render::FacePhoto> face;  ///< an ellipsoid dressed as the head model instead
};

/// Ground-truth ids: the scene's object i is i + 1; these mark the rest.
inline constexpr uint16_t kLeftArmTruthId = 101, kRightArmTruthId = 102,
                          kPersonHeadTruthId = 150, kPersonTorsoTruthId = 151, kPersonArmTruthId = 152,
                          kTableTruthId = 200;

/// The simulated robot at its table: a Simbody world with the 7-joint head, two 6-joint
/// series-elastic arms, the table and the scene's objects in compliant contact. Time only
/// moves in Step(); the world is deterministic for a given scene and command sequence.
/// Not thread-safe: one thread owns it.
class SimWorld {
 public:
  /// @throws std::invalid_argument if !options.IsValid().
  /// @throws SceneError if the scene cannot be built.
  SimWorld(const SceneSpec& scene, const SimOptions& options = {});
  ~SimWorld();
  SimWorld(const SimWorld&) = delete;
  SimWorld& operator=(const SimWorld&) = delete;

  /// Advances `steps` physics steps of options.physics_step_s (controllers run each step).
  void Step(int steps = 1);
  /// Simulation time, s since the start or the last Reset().
  double time_s() const;
  /// Back to the scene's initial state at t = 0, controllers holding the start pose.
  void Reset();

  /// Head: position or velocity control. @throws RobotCommandError for NaN or a value
  /// outside the joint's limits.
  void SetHeadPosition(HeadJoint joint, double q_rad);
  void SetHeadVelocity(HeadJoint joint, double v_rad_s);
  HeadJointState head_joint(HeadJoint joint) const;
  /// The 3-axis gyro on the head: angular velocity of the head in its own frame, rad/s.
  Eigen::Vector3d gyro_rad_s() const;

  /// Arms: joint angle (outer loop) or joint torque (inner loop only).
  /// @throws RobotCommandError for NaN or a value outside the limits.
  void SetArmPosition(Arm arm, ArmJoint joint, double q_rad);
  void SetArmTorque(Arm arm, ArmJoint joint, double torque_nm);
  ArmJointState arm_joint(Arm arm, ArmJoint joint) const;
  /// Tip of the flipper in the world frame, from the arm's own kinematics.
  Eigen::Vector3d hand_position(Arm arm) const;
  /// Arm angles that put the flipper tip at `target_W` (damped least squares from the
  /// current angles, within the limits); the best reachable if it is out of reach.
  std::array<double, kArmJointCount> SolveArmReach(Arm arm, const Eigen::Vector3d& target_W) const;

  /// Camera optical frame of an eye in the world (x right, y down, z along the gaze).
  Eigen::Isometry3d X_WorldEye(Eye eye) const;

  /// Everything the cameras can see (table, objects, arms), fixed for the world's life.
  const std::vector<Visual>& visuals() const;
  /// Pose of each visual now, in visuals() order: shape centred at the origin, a
  /// cylinder's axis along z.
  std::vector<Eigen::Isometry3d> visual_poses() const;

  /// Simulator truth: the person's head frame (x through the face, z up) in the world now;
  /// identity if the scene has no person.
  Eigen::Isometry3d X_WorldPersonHead() const;

  /// A poke by the person's hand (thesis 6.4): it reaches out and sweeps through object
  /// `object_id` towards `direction_rad` (world, about z: 0 away from the robot, pi towards
  /// it), as a scene's person.pokes do at their times. @throws NoSuchObject for an unknown
  /// object, NotNow for a scene without a person or a hand still on its last poke, and
  /// std::invalid_argument for a non-finite direction.
  void PersonPoke(const std::string& object_id, double direction_rad);
  /// True while the person's hand is on a poke.
  bool person_poking() const;
  /// Simulator truth: the centre of the person's hand in the world; zero without a person.
  Eigen::Vector3d person_hand_position() const;

  /// Simulator truth about every object, in scene order.
  std::vector<ObjectTruth> objects() const;

  /// Strikes object `object_id`: its centre moves at `v_W` (world, m/s) from now on, its
  /// spin unchanged. A stand-in for an arm's poke in soak tests. @throws
  /// NoSuchObject for an unknown id, std::invalid_argument for a non-finite velocity.
  void Push(const std::string& object_id, const Eigen::Vector3d& v_W);

  /// Moves object `object_id` by hand, as a person tidying the table does: to `xy_W` on the
  /// table (world x, y; at rest, the right way up and turned as the scene had it), or with none, taken
  /// away, out of every view, until Reset(). @throws NoSuchObject for an unknown id,
  /// std::invalid_argument for a place off the table or not finite, NotNow for a place
  /// another object on the table covers part of.
  void Place(const std::string& object_id, const std::optional<Eigen::Vector2d>& xy_W);

  const SceneSpec& scene() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gazed::sim
