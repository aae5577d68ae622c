// Building the Simbody world: table, objects, head and arms.
#include <cmath>

#include "robot_sim/sim_world_impl.h"

namespace gazed::sim {
namespace {

using SimTK::MassProperties;
using SimTK::Rotation;
using SimTK::Transform;
using SimTK::UnitVec3;
using SimTK::Vec3;

// Compliant contact: plane-strain modulus (Pa) and Hunt-Crossley dissipation (s/m).
SimTK::ContactMaterial Material(double friction) {
  return SimTK::ContactMaterial(2e6, 0.5, friction, 0.8 * friction, 0.0);
}

// A revolute mobilizer whose axis is `axis` (in the parent frame) at `location`.
SimTK::MobilizedBody::Pin Revolute(SimTK::MobilizedBody& parent, const Vec3& location,
                                   const Vec3& axis, const SimTK::Body& body) {
  const Rotation R_ParentJoint(UnitVec3(axis), SimTK::ZAxis);
  return SimTK::MobilizedBody::Pin(parent, Transform(R_ParentJoint, location), body,
                                   Transform(R_ParentJoint, Vec3(0)));
}

SimTK::Body::Rigid BoxBody(double mass, const Vec3& half) {
  return SimTK::Body::Rigid(MassProperties(mass, Vec3(0), mass * SimTK::UnitInertia::brick(half)));
}

// Mass properties of a body whose mass centre is at `com` (body frame), with `central`
// the unit inertia about the mass centre.
MassProperties OffsetMass(double mass, const Vec3& com, const SimTK::UnitInertia& central) {
  return MassProperties(mass, com, (mass * central).shiftFromMassCenter(-com, mass));
}

Visual Shape(Visual::Shape shape, const Vec3& size, const Eigen::Vector3f& rgb, uint16_t id,
             const std::string& texture = "") {
  return Visual{shape, Eigen::Vector3d(size[0], size[1], size[2]), rgb, texture, id, std::nullopt};
}

// A scene's texture file: relative to the scene file's directory unless absolute.
std::string TexturePath(const SceneSpec& scene, const std::string& texture) {
  if (texture.empty() || texture.front() == '/') return texture;
  return scene.directory + "/" + texture;
}

// Turns a visual's z (a cylinder's axis) onto the body's x or y.
const Rotation kZToX(M_PI / 2, SimTK::YAxis), kZToY(-M_PI / 2, SimTK::XAxis);

}  // namespace

void SimWorld::Impl::AddVisual(const SimTK::MobilizedBody& body, const Transform& X_BodyVisual,
                               const Visual& visual) {
  visuals.push_back(visual);
  visual_frames.emplace_back(body, X_BodyVisual);
}

void SimWorld::Impl::AddTable() {
  // The table top is a contact plane (Simbody's half-space is x > 0: turn x down).
  const Transform X_GroundTop(Rotation(M_PI / 2, SimTK::YAxis), Vec3(0, 0, scene.table.height_m));
  // The plane is infinite, so the arms, which hang below it beside the table, share a
  // clique with it: they strike objects but pass through the table.
  SimTK::ContactSurface top(SimTK::ContactGeometry::HalfSpace(), Material(scene.friction));
  for (SimTK::ContactCliqueId clique : arm_cliques) top.joinClique(clique);
  top.joinClique(person_clique);  // so does the person's hand, which rests below it
  matter.Ground().updBody().addContactSurface(X_GroundTop, top);
  const TableSpec& t = scene.table;
  const double thickness = 0.04;
  const std::string texture = TexturePath(scene, t.texture);
  AddVisual(matter.Ground(),
            Transform(Vec3((t.x_range[0] + t.x_range[1]) / 2, 0, t.height_m - thickness / 2)),
            Shape(Visual::Shape::kBox, Vec3(t.x_range[1] - t.x_range[0], 2 * t.half_width_m, thickness),
                  t.rgb, kTableTruthId, texture));
}

void SimWorld::Impl::AddObject(const ObjectSpec& spec) {
  const double table = scene.table.height_m, mass = spec.mass_kg;
  const Vec3 size(spec.size.x(), spec.size.y(), spec.size.z());
  const SimTK::ContactCliqueId clique = SimTK::ContactSurface::createNewContactClique();
  auto surface = [&](const SimTK::ContactGeometry& geometry) {
    // Meshes touch through an elastic foundation layer of this thickness, m.
    const double thickness = SimTK::ContactGeometry::TriangleMesh::isInstance(geometry) ? 0.005 : 1;
    SimTK::ContactSurface contact_surface(geometry, Material(scene.friction), thickness);
    contact_surface.joinClique(clique);  // an object's own parts never collide
    return contact_surface;
  };
  double rest_height = size[2] / 2;
  const uint16_t truth_id = static_cast<uint16_t>(objects.size() + 1);
  const std::string texture = TexturePath(scene, spec.texture);
  Visual visual = Shape(Visual::Shape::kBox, size, spec.rgb, truth_id, texture);
  Transform X_BodyVisual;
  SimTK::Body::Rigid body;
  switch (spec.kind) {
    case ObjectKind::kCube: {
      body = BoxBody(mass, size / 2);
      body.addContactSurface(Transform(), surface(SimTK::ContactGeometry::TriangleMesh(
                                             SimTK::PolygonalMesh::createBrickMesh(size / 2, 1))));
      break;
    }
    case ObjectKind::kBall: {
      const double radius = size[0] / 2;
      body = SimTK::Body::Rigid(MassProperties(mass, Vec3(0), mass * SimTK::UnitInertia::sphere(radius)));
      body.addContactSurface(Transform(), surface(SimTK::ContactGeometry::Sphere(radius)));
      rest_height = radius;
      visual = Shape(Visual::Shape::kSphere, size, spec.rgb, truth_id, texture);
      break;
    }
    case ObjectKind::kBottle: {
      // A row of spheres along x rolls like a cylinder across its axis and cannot roll along it.
      const double radius = size[1] / 2, half_length = size[0] / 2 - radius;
      body = SimTK::Body::Rigid(MassProperties(
          mass, Vec3(0), mass * SimTK::UnitInertia::cylinderAlongX(radius, size[0] / 2)));
      const int count = std::max(2, static_cast<int>(std::ceil(2 * half_length / radius)) + 1);
      for (int i = 0; i < count; ++i) {
        const double x = -half_length + 2 * half_length * i / (count - 1);
        body.addContactSurface(Transform(Vec3(x, 0, 0)), surface(SimTK::ContactGeometry::Sphere(radius)));
      }
      rest_height = radius;
      visual = Shape(Visual::Shape::kCylinder, Vec3(size[1], size[1], size[0]), spec.rgb, truth_id, texture);
      X_BodyVisual = Transform(kZToX);
      break;
    }
    case ObjectKind::kCar: {
      // Chassis from wheel-centre height to the roof; four wheels on axles along y.
      const double wheel = 0.3 * size[2], chassis_mass = 0.8 * mass;
      const Vec3 half(size[0] / 2, size[1] / 2, (size[2] - wheel) / 2);
      const Vec3 chassis_centre(0, 0, wheel + half[2] - size[2] / 2);
      body = SimTK::Body::Rigid(OffsetMass(chassis_mass, chassis_centre, SimTK::UnitInertia::brick(half)));
      body.addContactSurface(Transform(chassis_centre),
                             surface(SimTK::ContactGeometry::TriangleMesh(
                                 SimTK::PolygonalMesh::createBrickMesh(half, 1))));
      const SimTK::Transform X_GroundCar(Rotation(spec.yaw_rad, SimTK::ZAxis),
                                         Vec3(spec.position_xy.x(), spec.position_xy.y(), table + size[2] / 2));
      SimTK::MobilizedBody::Free chassis(matter.Ground(), X_GroundCar, body, Transform());
      AddVisual(chassis, Transform(chassis_centre), Shape(Visual::Shape::kBox, 2 * half, spec.rgb, truth_id, texture));
      const double wheel_mass = 0.05 * mass;
      for (double x : {-0.32 * size[0], 0.32 * size[0]}) {
        for (double y : {-(half[1] - wheel / 2), half[1] - wheel / 2}) {
          // A tyre's mass is at its rim (a ring's inertia): a solid sphere's made it stiff.
          SimTK::Body::Rigid wheel_body(MassProperties(wheel_mass, Vec3(0), wheel_mass * SimTK::UnitInertia(wheel * wheel)));
          // Rubber tyres: they grip sideways, so the car rolls rather than skids.
          SimTK::ContactSurface tyre(SimTK::ContactGeometry::Sphere(wheel), Material(1.2));
          tyre.joinClique(clique);
          wheel_body.addContactSurface(Transform(), tyre);
          SimTK::MobilizedBody axle = Revolute(chassis, Vec3(x, y, wheel - size[2] / 2), Vec3(0, 1, 0), wheel_body);
          SimTK::Force::MobilityLinearDamper(forces, axle, SimTK::MobilizerUIndex(0), 1e-4);
          AddVisual(axle, Transform(kZToY), Shape(Visual::Shape::kCylinder, Vec3(2 * wheel, 2 * wheel, wheel),
                                                  Eigen::Vector3f(0.1f, 0.1f, 0.1f), truth_id));
        }
      }
      objects.push_back({spec, chassis});
      return;
    }
  }
  const Transform X_GroundObject(Rotation(spec.yaw_rad, SimTK::ZAxis),
                                 Vec3(spec.position_xy.x(), spec.position_xy.y(), table + rest_height));
  SimTK::MobilizedBody::Free free_body(matter.Ground(), X_GroundObject, body, Transform());
  AddVisual(free_body, X_BodyVisual, visual);
  // Rolling resistance: a little damping on the object's spin.
  for (int u = 0; u < 3; ++u) {
    SimTK::Force::MobilityLinearDamper(forces, free_body, SimTK::MobilizerUIndex(u), 1e-3);
  }
  objects.push_back({spec, free_body});
}

void SimWorld::Impl::AddHead() {
  using G = RobotGeometry;
  const Vec3 kX(1, 0, 0), kY(0, 1, 0), kZ(0, 0, 1);
  auto add = [&](SimTK::MobilizedBody& parent, const Vec3& at, const Vec3& axis, double mass,
                 const Vec3& half, HeadJoint joint) {
    SimTK::MobilizedBody::Pin pin = Revolute(parent, at, axis, BoxBody(mass, half));
    const JointServo::Options& servo = HeadJointOptions(joint);
    // Hard stops just past the servo limits, where a real head has its end stops.
    SimTK::Force::MobilityLinearStop(forces, pin, SimTK::MobilizerQIndex(0), 200 * servo.kp,
                                     0.5, servo.min_rad - 0.02, servo.max_rad + 0.02);
    head.push_back({pin, JointServo(servo)});
    return pin;
  };
  SimTK::MobilizedBody ground = matter.Ground();
  // Neck tilt positive looks down: about +y in a z-up, x-forward frame.
  SimTK::MobilizedBody neck_pan = add(ground, Vec3(0, 0, G::kNeckBaseHeight), kZ, 1.5, Vec3(0.05, 0.05, 0.03), HeadJoint::kNeckPan);
  SimTK::MobilizedBody neck_tilt = add(neck_pan, Vec3(0, 0, 0.04), kY, 1.5, Vec3(0.04, 0.05, 0.05), HeadJoint::kNeckTilt);
  SimTK::MobilizedBody head_tilt = add(neck_tilt, Vec3(0, 0, 0.10), kY, 1.0, Vec3(0.05, 0.06, 0.03), HeadJoint::kHeadTilt);
  head_body = add(head_tilt, Vec3(0, 0, 0.03), kX, 2.0, Vec3(0.08, 0.09, 0.07), HeadJoint::kHeadRoll);
  SimTK::MobilizedBody eye_tilt = add(head_body, Vec3(0.09, 0, 0.04), kY, 0.04, Vec3(0.01, 0.05, 0.01), HeadJoint::kEyeTilt);
  for (Eye eye : {Eye::kLeft, Eye::kRight}) {
    const double y = (eye == Eye::kLeft ? 0.5 : -0.5) * G::kEyeSeparation;
    eyes[static_cast<int>(eye)] = add(eye_tilt, Vec3(0.01, y, 0), kZ, 0.05, Vec3(0.02, 0.015, 0.015),
                                      eye == Eye::kLeft ? HeadJoint::kLeftEyePan : HeadJoint::kRightEyePan);
  }
}

void SimWorld::Impl::AddPerson() {
  const PersonSpec& person = scene.person;
  person_head_visual = static_cast<int>(visuals.size());
  Visual face = Shape(Visual::Shape::kEllipsoid, 2 * Vec3(person.head_radii[0], person.head_radii[1], person.head_radii[2]),
                      person.face_photo ? Eigen::Vector3f(1, 1, 1) : person.skin_rgb, kPersonHeadTruthId);
  face.face = person.face_photo;
  AddVisual(matter.Ground(), Transform(), face);
  person_torso_visual = static_cast<int>(visuals.size());
  AddVisual(matter.Ground(), Transform(),
            Shape(Visual::Shape::kBox, Vec3(0.22, 0.40, 0.50), person.shirt_rgb, kPersonTorsoTruthId));
  // The right arm: a sleeve and a forearm drawn between the shoulder, the elbow and the
  // hand; the hand is a body that strikes objects.
  using A = PersonArmGeometry;
  person_upper_arm_visual = static_cast<int>(visuals.size());
  AddVisual(matter.Ground(), Transform(), Shape(Visual::Shape::kCylinder, Vec3(0.08, 0.08, A::kUpperArm), person.shirt_rgb, kPersonArmTruthId));
  person_forearm_visual = static_cast<int>(visuals.size());
  AddVisual(matter.Ground(), Transform(), Shape(Visual::Shape::kCylinder, Vec3(0.055, 0.055, A::kForearm - 0.04), person.skin_rgb, kPersonArmTruthId));
  person_hand_rest = PersonHandRest(person);
  SimTK::Body::Rigid hand(MassProperties(A::kHandMass, Vec3(0), A::kHandMass * SimTK::UnitInertia::sphere(A::kHandRadius)));
  SimTK::ContactSurface palm(SimTK::ContactGeometry::Sphere(A::kHandRadius), Material(0.8));
  palm.joinClique(person_clique);
  hand.addContactSurface(Transform(), palm);
  const Eigen::Vector3d& rest = person_hand_rest;
  person_hand = SimTK::MobilizedBody::Translation(matter.Ground(), Transform(Vec3(rest.x(), rest.y(), rest.z())), hand, Transform());
  AddVisual(person_hand, Transform(), Shape(Visual::Shape::kEllipsoid, Vec3(0.10, 0.085, 0.06), person.skin_rgb, kPersonArmTruthId));
}

void SimWorld::Impl::AddArm(Arm arm) {
  using G = RobotGeometry;
  const double side = arm == Arm::kLeft ? 1 : -1;
  const Vec3 kY(0, -1, 0), kZ(0, 0, 1);  // pitch about -y: positive swings forward
  const SimTK::ContactCliqueId clique = arm_cliques[static_cast<int>(arm)];
  std::vector<ArmActuator>& joints = arms[static_cast<int>(arm)];
  SimTK::MobilizedBody parent = matter.Ground();
  // Each joint's link: where its axis is on the parent, the axis, mass, length, and the
  // contact spheres along it. The flipper is a paddle; the others are drawn as cylinders.
  struct Link { Vec3 at; Vec3 axis; double mass, length; int spheres; double radius; bool paddle; };
  const Link links[] = {
      {Vec3(0, side * G::kShoulderOffset, G::kShoulderHeight), kY, 0.5, 0.0, 0, 0, false},
      {Vec3(0), Vec3(side, 0, 0), 1.2, G::kUpperArm, 0, 0, false},
      {Vec3(0, 0, -G::kUpperArm), kZ, 0.3, 0.0, 0, 0, false},
      {Vec3(0), kY, 0.8, G::kForearm, 3, 0.03, false},
      {Vec3(0, 0, -G::kForearm), kZ, 0.2, 0.0, 0, 0, false},
      {Vec3(0), kY, 0.3, G::kFlipper, 4, 0.025, true},
  };
  for (int j = 0; j < kArmJointCount; ++j) {
    const Link& link = links[j];
    const double length = std::max(link.length, 0.04);
    SimTK::Body::Rigid body(OffsetMass(link.mass, Vec3(0, 0, -length / 2),
                                       SimTK::UnitInertia::cylinderAlongZ(0.03, length / 2)));
    for (int s = 0; s < link.spheres; ++s) {
      SimTK::ContactSurface sphere(SimTK::ContactGeometry::Sphere(link.radius), Material(0.6));
      sphere.joinClique(clique);  // links of one arm never collide with each other
      body.addContactSurface(Transform(Vec3(0, 0, -link.length * (s + 1) / link.spheres)), sphere);
    }
    const SeaJoint::Options& sea = ArmJointOptions(static_cast<ArmJoint>(j));
    SimTK::MobilizedBody::Pin pin = Revolute(parent, link.at, link.axis, body);
    SimTK::Force::MobilityLinearStop(forces, pin, SimTK::MobilizerQIndex(0), 50 * sea.kp, 0.5,
                                     sea.min_rad - 0.02, sea.max_rad + 0.02);
    joints.push_back({pin, SeaJoint(sea)});
    if (link.length > 0) {
      const uint16_t id = arm == Arm::kLeft ? kLeftArmTruthId : kRightArmTruthId;
      const Eigen::Vector3f grey(0.6f, 0.6f, 0.65f);
      AddVisual(pin, Transform(Vec3(0, 0, -link.length / 2)),
                link.paddle ? Shape(Visual::Shape::kBox, Vec3(0.05, 0.012, link.length), grey, id)
                                  : Shape(Visual::Shape::kCylinder, Vec3(0.06, 0.06, link.length), grey, id));
    }
    parent = pin;
  }
  flippers[static_cast<int>(arm)] = parent;
}

}  // namespace gazed::sim
