#pragma once
// Private to robot_sim (includes Simbody, so C++17 only): the state behind SimWorld.

#include <Simbody.h>

#include <array>
#include <vector>

#include "robot_sim/person_hand.h"
#include "robot_sim/sim_world.h"

namespace gazed::sim {

/// A head joint: its mobilizer and servo.
struct HeadActuator {
  SimTK::MobilizedBody body;
  JointServo servo;
  double torque = 0;
};

/// An arm joint: its mobilizer and series-elastic actuator.
struct ArmActuator {
  SimTK::MobilizedBody body;
  SeaJoint sea;
  double torque = 0;
};

struct ObjectBody {
  ObjectSpec spec;
  SimTK::MobilizedBody body;
};

struct SimWorld::Impl {
  SceneSpec scene;
  SimOptions options;
  SimTK::MultibodySystem system;
  SimTK::SimbodyMatterSubsystem matter{system};
  SimTK::GeneralForceSubsystem forces{system};
  SimTK::ContactTrackerSubsystem tracker{system};
  SimTK::CompliantContactSubsystem contact{system, tracker};
  SimTK::Force::Gravity gravity{forces, matter, -SimTK::ZAxis, 9.81};
  SimTK::Force::DiscreteForces actuation{forces, matter};

  std::vector<HeadActuator> head;                     // indexed by HeadJoint
  std::array<std::vector<ArmActuator>, 2> arms;       // indexed by Arm, then ArmJoint
  std::array<SimTK::MobilizedBody, 2> eyes;           // camera bodies, by Eye
  std::array<SimTK::MobilizedBody, 2> flippers;       // last arm link, by Arm
  SimTK::MobilizedBody head_body;                     // carries the gyro
  std::vector<ObjectBody> objects;
  std::array<SimTK::ContactCliqueId, 2> arm_cliques{SimTK::ContactSurface::createNewContactClique(),
                                                    SimTK::ContactSurface::createNewContactClique()};
  SimTK::ContactCliqueId person_clique = SimTK::ContactSurface::createNewContactClique();

  std::vector<Visual> visuals;
  std::vector<std::pair<SimTK::MobilizedBody, SimTK::Transform>> visual_frames;  // X_BodyVisual
  int person_head_visual = -1, person_torso_visual = -1;  // posed by the script, not Simbody
  int person_upper_arm_visual = -1, person_forearm_visual = -1;  // posed from where the hand is
  SimTK::MobilizedBody person_hand;  // a translation from its rest; invalid without a person
  Eigen::Vector3d person_hand_rest = Eigen::Vector3d::Zero();
  HandPath person_hand_path;         // the poke it is on, if any
  size_t next_person_poke = 0;       // of scene.person.pokes
  std::vector<size_t> away;          // objects taken away (SimWorld::Place), in `objects`

  /// Puts object `object` at `p_W` at rest, its orientation kept, in `s`.
  void PlaceAt(const ObjectBody& object, SimTK::State& s, const SimTK::Vec3& p_W) const;
  /// Objects taken away fall freely high above the robot; caught again before they fall far.
  void HoldAway(SimTK::State& s);

  SimTK::State initial_state;
  std::unique_ptr<SimTK::Integrator> integrator;

  Impl(const SceneSpec& scene_spec, const SimOptions& sim_options);

  /// Builders (sim_bodies.cc).
  void AddTable();
  void AddObject(const ObjectSpec& spec);
  void AddHead();
  void AddArm(Arm arm);
  void AddPerson();
  void AddVisual(const SimTK::MobilizedBody& body, const SimTK::Transform& X_BodyVisual, const Visual& visual);

  /// Runs every controller for one period on `state` and stores the torques in it.
  void Control(SimTK::State& state);
  /// The person's hand: follows its path (a stiff PD servo with gravity compensation).
  void ControlPersonHand(SimTK::State& state);
  /// Starts the scene's scripted person pokes that are due.
  void StartScriptedPokes();
  void StartPersonPoke(const ObjectBody& object, double direction_rad);
  /// The object `id`. @throws NoSuchObject naming the scene's objects.
  const ObjectBody& Object(const std::string& id) const;
  Eigen::Vector3d PersonHandPosition() const;
  bool has_person_hand() const { return !person_hand.isEmptyHandle(); }
  const SimTK::State& state() const { return integrator->getState(); }
};

/// Flipper tip in the flipper's body frame.
inline const SimTK::Vec3 kFlipperTip(0, 0, -RobotGeometry::kFlipper);

}  // namespace gazed::sim
