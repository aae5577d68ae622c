#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "common/option_checks.h"
#include "common/units.h"
#include "robot_sim/person.h"
#include "robot_sim/sim_world_impl.h"

namespace gazed::sim {
namespace {

// Start looking down at the middle of the table, rad.
constexpr double kInitialNeckTilt = 0.6, kInitialHeadTilt = 0.45;

Eigen::Isometry3d ToEigen(const SimTK::Transform& X) {
  Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.linear()(r, c) = X.R().asMat33()(r, c);
    out.translation()[r] = X.p()[r];
  }
  return out;
}

Eigen::Vector3d ToEigen(const SimTK::Vec3& v) { return {v[0], v[1], v[2]}; }

const SimOptions& Checked(const SimOptions& options) {
  if (std::string error; !options.IsValid(&error)) throw std::invalid_argument("sim options: " + error);
  return options;
}

}  // namespace

bool SimOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.Positive("physics_step_s", physics_step_s);
  check.Require(accuracy > 0 && accuracy < 1, "accuracy", accuracy, "in (0, 1)");
  return check.Done(error);
}

SimWorld::Impl::Impl(const SceneSpec& scene_spec, const SimOptions& sim_options)
    : scene(scene_spec), options(sim_options) {
  // Stick-slip transition, m/s: low enough that a slow push does not creep the cube, high
  // enough that the car's light wheels keep the dynamics from stalling the integrator.
  contact.setTransitionVelocity(2e-3);
  AddTable();
  for (const ObjectSpec& object : scene.objects) AddObject(object);
  AddHead();
  AddArm(Arm::kLeft);
  AddArm(Arm::kRight);
  if (scene.person.present) AddPerson();
  initial_state = system.realizeTopology();
  head[static_cast<int>(HeadJoint::kNeckTilt)].body.setOneQ(initial_state, 0, kInitialNeckTilt);
  head[static_cast<int>(HeadJoint::kHeadTilt)].body.setOneQ(initial_state, 0, kInitialHeadTilt);
  system.realizeModel(initial_state);
  system.realize(initial_state, SimTK::Stage::Position);
  integrator = std::make_unique<SimTK::RungeKuttaMersonIntegrator>(system);
  integrator->setAccuracy(options.accuracy);
  integrator->setAllowInterpolation(false);
}

void SimWorld::Impl::Control(SimTK::State& s) {
  system.realize(s, SimTK::Stage::Velocity);
  SimTK::Vector gravity_forces;
  matter.multiplyBySystemJacobianTranspose(s, gravity.getBodyForces(s), gravity_forces);
  const double dt = options.physics_step_s;
  for (HeadActuator& joint : head) {
    const double g = gravity_forces[joint.body.getFirstUIndex(s)];
    joint.torque = joint.servo.Step(dt, joint.body.getOneQ(s, 0), joint.body.getOneU(s, 0), g);
    actuation.setOneMobilityForce(s, joint.body, SimTK::MobilizerUIndex(0), joint.torque);
  }
  for (auto& arm : arms) {
    for (ArmActuator& joint : arm) {
      const double g = gravity_forces[joint.body.getFirstUIndex(s)];
      joint.torque = joint.sea.Step(dt, joint.body.getOneQ(s, 0), joint.body.getOneU(s, 0), g);
      actuation.setOneMobilityForce(s, joint.body, SimTK::MobilizerUIndex(0), joint.torque);
    }
  }
  if (has_person_hand()) ControlPersonHand(s);
}

void SimWorld::Impl::ControlPersonHand(SimTK::State& s) {
  constexpr double kStiffness = 400, kDamping = 25;  // N/m, N s/m: about 2 mm behind when pushing an object
  Eigen::Vector3d p, v;
  person_hand_path.At(s.getTime(), &p, &v);
  if (person_hand_path.empty()) p = person_hand_rest;
  const SimTK::Vector q = person_hand.getQAsVector(s), u = person_hand.getUAsVector(s);
  for (int i = 0; i < 3; ++i) {
    const double at = person_hand_rest[i] + q[i];
    const double weight = i == 2 ? PersonArmGeometry::kHandMass * 9.81 : 0;
    actuation.setOneMobilityForce(s, person_hand, SimTK::MobilizerUIndex(i), kStiffness * (p[i] - at) + kDamping * (v[i] - u[i]) + weight);
  }
}

void SimWorld::Impl::StartPersonPoke(const ObjectBody& object, double direction_rad) {
  system.realize(state(), SimTK::Stage::Position);
  const SimTK::Vec3 at = object.body.getBodyOriginLocation(state());
  person_hand_path = PlanPersonPoke(PersonHandPosition(), person_hand_rest, Eigen::Vector3d(at[0], at[1], at[2]),
                                    direction_rad, scene.table.height_m, state().getTime());
}

void SimWorld::Impl::StartScriptedPokes() {
  const std::vector<PersonPokeSpec>& pokes = scene.person.pokes;
  const double t = state().getTime();
  if (next_person_poke >= pokes.size() || pokes[next_person_poke].at_s > t || t < person_hand_path.end_s()) return;
  const PersonPokeSpec& poke = pokes[next_person_poke++];
  StartPersonPoke(Object(poke.object), Rad(poke.direction_deg));  // the scene's parser checked the id
}

const ObjectBody& SimWorld::Impl::Object(const std::string& id) const {
  for (const ObjectBody& object : objects) {
    if (object.spec.id == id) return object;
  }
  std::string ids;
  for (const ObjectBody& object : objects) ids += (ids.empty() ? "" : ", ") + object.spec.id;
  throw NoSuchObject("no object '" + id + "' in the scene (it has: " + (ids.empty() ? "none" : ids) + ")");
}

Eigen::Vector3d SimWorld::Impl::PersonHandPosition() const {
  const SimTK::Vector q = person_hand.getQAsVector(state());
  return person_hand_rest + Eigen::Vector3d(q[0], q[1], q[2]);
}

SimWorld::SimWorld(const SceneSpec& scene, const SimOptions& options)
    : impl_(std::make_unique<Impl>(scene, Checked(options))) {
  Reset();
}

SimWorld::~SimWorld() = default;

void SimWorld::Reset() {
  impl_->integrator->initialize(impl_->initial_state);
  const SimTK::State& s = impl_->state();
  for (HeadActuator& joint : impl_->head) joint.servo.Reset(joint.body.getOneQ(s, 0));
  for (auto& arm : impl_->arms) {
    for (ArmActuator& joint : arm) joint.sea.Reset(joint.body.getOneQ(s, 0));
  }
  impl_->person_hand_path = {};
  impl_->next_person_poke = 0;
  impl_->away.clear();
}

void SimWorld::Step(int steps) {
  SimTK::Integrator& integrator = *impl_->integrator;
  for (int i = 0; i < steps; ++i) {
    if (impl_->has_person_hand()) impl_->StartScriptedPokes();
    if (!impl_->away.empty()) impl_->HoldAway(integrator.updAdvancedState());
    impl_->Control(integrator.updAdvancedState());
    integrator.reinitialize(SimTK::Stage::Dynamics, false);  // torques changed
    const double until = integrator.getTime() + impl_->options.physics_step_s;
    while (integrator.getTime() < until - 1e-12) integrator.stepTo(until);
  }
}

double SimWorld::time_s() const { return impl_->state().getTime(); }

void SimWorld::SetHeadPosition(HeadJoint joint, double q_rad) {
  CheckHeadPosition(joint, q_rad);
  impl_->head[static_cast<int>(joint)].servo.SetPositionTarget(q_rad);
}

void SimWorld::SetHeadVelocity(HeadJoint joint, double v_rad_s) {
  CheckHeadVelocity(joint, v_rad_s);
  impl_->head[static_cast<int>(joint)].servo.SetVelocityTarget(v_rad_s);
}

HeadJointState SimWorld::head_joint(HeadJoint joint) const {
  const HeadActuator& actuator = impl_->head[static_cast<int>(joint)];
  const SimTK::State& s = impl_->state();
  return {actuator.body.getOneQ(s, 0), actuator.body.getOneU(s, 0), actuator.torque,
          actuator.servo.setpoint()};
}

Eigen::Vector3d SimWorld::gyro_rad_s() const {
  const SimTK::State& s = impl_->state();
  impl_->system.realize(s, SimTK::Stage::Velocity);
  const SimTK::MobilizedBody& head = impl_->head_body;
  return ToEigen(~head.getBodyRotation(s) * head.getBodyAngularVelocity(s));
}

void SimWorld::SetArmPosition(Arm arm, ArmJoint joint, double q_rad) {
  CheckArmPosition(arm, joint, q_rad);
  impl_->arms[static_cast<int>(arm)][static_cast<int>(joint)].sea.SetPositionTarget(q_rad);
}

void SimWorld::SetArmTorque(Arm arm, ArmJoint joint, double torque_nm) {
  CheckArmTorque(arm, joint, torque_nm);
  impl_->arms[static_cast<int>(arm)][static_cast<int>(joint)].sea.SetTorqueTarget(torque_nm);
}

ArmJointState SimWorld::arm_joint(Arm arm, ArmJoint joint) const {
  const ArmActuator& actuator = impl_->arms[static_cast<int>(arm)][static_cast<int>(joint)];
  const SimTK::State& s = impl_->state();
  return {actuator.body.getOneQ(s, 0), actuator.body.getOneU(s, 0), actuator.sea.motor_angle(),
          actuator.sea.deflection(), actuator.torque, actuator.sea.desired_torque()};
}

Eigen::Vector3d SimWorld::hand_position(Arm arm) const {
  const SimTK::State& s = impl_->state();
  impl_->system.realize(s, SimTK::Stage::Position);
  return ToEigen(impl_->flippers[static_cast<int>(arm)].findStationLocationInGround(s, kFlipperTip));
}

Eigen::Isometry3d SimWorld::X_WorldEye(Eye eye) const {
  const SimTK::State& s = impl_->state();
  impl_->system.realize(s, SimTK::Stage::Position);
  // Eye body: x along the gaze, y left, z up. Optical frame: z along the gaze, x right, y down.
  const SimTK::Rotation R_EyeOptical(SimTK::Mat33(0, 0, 1, -1, 0, 0, 0, -1, 0), true);
  return ToEigen(impl_->eyes[static_cast<int>(eye)].getBodyTransform(s) *
                 SimTK::Transform(R_EyeOptical, SimTK::Vec3(0)));
}

std::vector<ObjectTruth> SimWorld::objects() const {
  const SimTK::State& s = impl_->state();
  impl_->system.realize(s, SimTK::Stage::Velocity);
  std::vector<ObjectTruth> truth;
  for (const ObjectBody& object : impl_->objects) {
    truth.push_back({object.spec.id, object.spec.kind, ToEigen(object.body.getBodyTransform(s)),
                     ToEigen(object.body.getBodyOriginVelocity(s))});
  }
  return truth;
}

void SimWorld::Push(const std::string& object_id, const Eigen::Vector3d& v_W) {
  if (!v_W.allFinite()) throw std::invalid_argument("a push needs a finite velocity");
  const ObjectBody& object = impl_->Object(object_id);
  SimTK::State& s = impl_->integrator->updAdvancedState();
  impl_->system.realize(s, SimTK::Stage::Position);
  object.body.setUToFitLinearVelocity(s, SimTK::Vec3(v_W.x(), v_W.y(), v_W.z()));
  impl_->integrator->reinitialize(SimTK::Stage::Velocity, false);
}

namespace {
// Taken away: high above the robot, out of every view, falling freely and caught again
// before it falls far (never below the table's contact plane, which is infinite).
constexpr double kAwayZ = 50;       // m
constexpr double kAwayFallM = 10;

// Each object away has its own place there: two in one would never stop pushing apart.
SimTK::Vec3 AwayPlace(size_t object) { return {0, static_cast<double>(object), kAwayZ}; }

// An object's footprint on the table: a rectangle about its centre, turned by its yaw.
struct Footprint {
  Eigen::Vector2d centre, half;  // m
  double yaw_rad;
};

Eigen::Vector2d HalfFootprint(const ObjectSpec& spec) {
  return spec.kind == ObjectKind::kBall ? Eigen::Vector2d::Constant(spec.size.x() / 2) : Eigen::Vector2d(spec.size.head<2>() / 2);
}

// Separating axes: two rectangles are apart if their projections on one of their four
// edge directions are.
bool Overlap(const Footprint& a, const Footprint& b) {
  for (const double edge_rad : {a.yaw_rad, a.yaw_rad + M_PI / 2, b.yaw_rad, b.yaw_rad + M_PI / 2}) {
    const auto reach = [edge_rad](const Footprint& f) {
      return std::abs(std::cos(f.yaw_rad - edge_rad)) * f.half.x() + std::abs(std::sin(f.yaw_rad - edge_rad)) * f.half.y();
    };
    const Eigen::Vector2d axis(std::cos(edge_rad), std::sin(edge_rad));
    if (std::abs(axis.dot(b.centre - a.centre)) >= reach(a) + reach(b)) return false;
  }
  return true;
}
}  // namespace

void SimWorld::Impl::PlaceAt(const ObjectBody& object, SimTK::State& s, const SimTK::Vec3& p_W) const {
  system.realize(s, SimTK::Stage::Position);
  // Set down the right way up, turned as the scene had it (a poke may have rolled it over).
  const SimTK::Transform X_GB(SimTK::Rotation(object.spec.yaw_rad, SimTK::ZAxis), p_W);
  // A free body's mobilizer frame on the ground is its pose at the start (sim_bodies.cc).
  object.body.setQToFitTransform(s, ~object.body.getInboardFrame(s) * X_GB * object.body.getOutboardFrame(s));
  object.body.setUToFitVelocity(s, SimTK::SpatialVec(SimTK::Vec3(0), SimTK::Vec3(0)));
}

void SimWorld::Impl::HoldAway(SimTK::State& s) {
  bool caught = false;
  for (const size_t i : away) {
    system.realize(s, SimTK::Stage::Position);
    if (objects[i].body.getBodyOriginLocation(s)[2] > kAwayZ - kAwayFallM) continue;
    PlaceAt(objects[i], s, AwayPlace(i));
    caught = true;
  }
  if (caught) integrator->reinitialize(SimTK::Stage::Position, false);
}

void SimWorld::Place(const std::string& object_id, const std::optional<Eigen::Vector2d>& xy_W) {
  const TableSpec& table = impl_->scene.table;
  if (xy_W && (!xy_W->allFinite() || xy_W->x() < table.x_range[0] || xy_W->x() > table.x_range[1] ||
               std::abs(xy_W->y()) > table.half_width_m)) {
    throw std::invalid_argument("a place on the table: x in [" + std::to_string(table.x_range[0]) + ", " +
                                std::to_string(table.x_range[1]) + "] m, |y| <= " + std::to_string(table.half_width_m) + " m");
  }
  const ObjectBody& object = impl_->Object(object_id);
  const size_t index = static_cast<size_t>(&object - impl_->objects.data());
  SimTK::State& s = impl_->integrator->updAdvancedState();
  if (xy_W) {
    // Set down inside another, the contact forces would stiffen the step until it never ends.
    const Footprint placed{*xy_W, HalfFootprint(object.spec), object.spec.yaw_rad};
    impl_->system.realize(s, SimTK::Stage::Position);
    for (size_t i = 0; i < impl_->objects.size(); ++i) {
      const ObjectBody& other = impl_->objects[i];
      if (i == index || std::find(impl_->away.begin(), impl_->away.end(), i) != impl_->away.end()) continue;
      const SimTK::Vec3 p = other.body.getBodyOriginLocation(s);
      const SimTK::UnitVec3 x = other.body.getBodyRotation(s).x();
      if (!Overlap(placed, {{p[0], p[1]}, HalfFootprint(other.spec), std::atan2(x[1], x[0])})) continue;
      std::ostringstream why;
      why.precision(2);
      why << std::fixed << "'" << object_id << "' would stand in '" << other.spec.id << "', at (" << p[0] << ", " << p[1]
          << ") m: choose a free place, or move '" << other.spec.id << "' first";
      throw NotNow(why.str());
    }
  }
  const auto at = std::find(impl_->away.begin(), impl_->away.end(), index);
  if (at != impl_->away.end()) impl_->away.erase(at);
  SimTK::State start = impl_->initial_state;  // the height it rests at, the right way up
  impl_->system.realize(start, SimTK::Stage::Position);
  const double z = object.body.getBodyOriginLocation(start)[2];
  constexpr double kLiftM = 0.003;  // set down from just above, to settle on the table
  if (xy_W) {
    impl_->PlaceAt(object, s, SimTK::Vec3(xy_W->x(), xy_W->y(), z + kLiftM));
  } else {
    impl_->PlaceAt(object, s, AwayPlace(index));
    impl_->away.push_back(index);
  }
  impl_->integrator->reinitialize(SimTK::Stage::Position, false);
}

const std::vector<Visual>& SimWorld::visuals() const { return impl_->visuals; }

std::vector<Eigen::Isometry3d> SimWorld::visual_poses() const {
  const SimTK::State& s = impl_->state();
  impl_->system.realize(s, SimTK::Stage::Position);
  std::vector<Eigen::Isometry3d> poses;
  for (const auto& [body, X_BodyVisual] : impl_->visual_frames) {
    poses.push_back(ToEigen(body.getBodyTransform(s) * X_BodyVisual));
  }
  if (impl_->person_head_visual >= 0) {
    const Eigen::Isometry3d X_WorldHead = X_WorldPersonHead();
    poses[impl_->person_head_visual] = X_WorldHead;
    // The torso stays upright below where the head rests.
    const PersonSpec& person = impl_->scene.person;
    Eigen::Isometry3d X_WorldTorso = Eigen::Isometry3d::Identity();
    X_WorldTorso.translation() = person.head_position - Eigen::Vector3d(0, 0, person.head_radii.z() + 0.24);  // shoulders under the chin
    const PersonArmPose arm = PosePersonArm(PersonShoulder(person), impl_->PersonHandPosition());
    X_WorldTorso.translation() += arm.shoulder - PersonShoulder(person);  // leaning in to reach
    poses[impl_->person_torso_visual] = X_WorldTorso;
    const auto segment = [](const Eigen::Vector3d& from, const Eigen::Vector3d& to) {  // a cylinder along z
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.linear() = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), to - from).toRotationMatrix();
      X.translation() = (from + to) / 2;
      return X;
    };
    poses[impl_->person_upper_arm_visual] = segment(arm.shoulder, arm.elbow);
    // The forearm ends at the wrist, short of the hand's centre.
    poses[impl_->person_forearm_visual] = segment(arm.elbow, arm.hand + (arm.elbow - arm.hand).normalized() * 0.04);
  }
  return poses;
}

void SimWorld::PersonPoke(const std::string& object_id, double direction_rad) {
  if (!std::isfinite(direction_rad)) throw std::invalid_argument("direction: a person's poke needs a finite direction");
  if (!impl_->has_person_hand()) throw NotNow("the scene has no person to poke with (add \"person\" to the scene file)");
  const ObjectBody& object = impl_->Object(object_id);
  if (person_poking()) throw NotNow("the person's hand is still on its last poke: try again in a few seconds");
  impl_->StartPersonPoke(object, direction_rad);
}

bool SimWorld::person_poking() const { return time_s() < impl_->person_hand_path.end_s(); }

Eigen::Vector3d SimWorld::person_hand_position() const {
  return impl_->has_person_hand() ? impl_->PersonHandPosition() : Eigen::Vector3d::Zero();
}

Eigen::Isometry3d SimWorld::X_WorldPersonHead() const {
  if (!impl_->scene.person.present) return Eigen::Isometry3d::Identity();
  return PersonHeadPose(impl_->scene.person, time_s());
}

const SceneSpec& SimWorld::scene() const { return impl_->scene; }

}  // namespace gazed::sim
