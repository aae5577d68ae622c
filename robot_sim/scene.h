#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "robot_sim/render/head_model.h"

namespace gazed::sim {

/// A scene description error, naming the file and the field to fix.
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The four object kinds of thesis figure 7-1, by how they roll.
enum class ObjectKind {
  kCube,    ///< does not roll: slides
  kCar,     ///< rolls along its long axis (x of the object frame) on four wheels
  kBottle,  ///< lies on its side (axis = x of the object frame), rolls across that axis
  kBall,    ///< rolls any way
};

/// One object on the table. World frame: z up, x forward from the robot, metres.
struct ObjectSpec {
  std::string id;                          ///< unique, e.g. "car"; names it in ground truth
  ObjectKind kind = ObjectKind::kCube;
  Eigen::Vector3d size{0.06, 0.06, 0.06};  ///< cube: edges; car: length, width, height;
                                           ///< bottle: length, diameter, -; ball: diameter
  double mass_kg = 0.2;
  Eigen::Vector2d position_xy{0.5, 0.0};   ///< on the table top, world x, y
  double yaw_rad = 0;                      ///< rotation about world z
  Eigen::Vector3f rgb{0.8f, 0.2f, 0.2f};   ///< colour, 0..1 each
  std::string texture;                     ///< optional image file, relative to the scene unless absolute
};

/// The table the robot sits at. Its top is a plane of contact; its extent is for drawing.
struct TableSpec {
  double height_m = 0.75;                  ///< top above the floor
  Eigen::Vector2d x_range{0.25, 1.05};     ///< world x of the near and far edges
  double half_width_m = 0.6;               ///< world y extent either side of 0
  Eigen::Vector3f rgb{0.55f, 0.40f, 0.25f};
  std::string texture;
};

/// A poke by the person's hand (thesis 6.4), scripted: at `at_s` of sim time the hand
/// reaches out and sweeps through `object` towards `direction_deg` (world, about z: 0 away
/// from the robot, 180 towards it).
struct PersonPokeSpec {
  std::string object;
  double at_s = 0;
  double direction_deg = 180;
};

/// A person across the table from the robot (thesis 8.7): a head with a face texture on
/// a torso, and a right arm whose hand can poke the objects. The head follows a scripted
/// 6-DOF trajectory: sinusoids about a rest pose.
struct PersonSpec {
  bool present = false;
  Eigen::Vector3d head_position{1.35, 0.0, 1.25};  ///< rest position of the head centre, world
  Eigen::Vector3d head_radii{0.09, 0.075, 0.115};  ///< semi-axes: through the face, ear to ear, up
  Eigen::Vector3f skin_rgb{0.85f, 0.68f, 0.58f};
  Eigen::Vector3f shirt_rgb{0.2f, 0.3f, 0.6f};
  std::string face;  ///< a name in the faces catalogue (robot_sim/faces/faces.json), or empty
  std::optional<render::FacePhoto> face_photo;  ///< that entry, its photo found on disk
  /// Amplitudes of the scripted motion: yaw, pitch, roll in degrees; x, y, z in metres.
  Eigen::Vector3d rotation_amplitude_deg{30, 15, 10};
  Eigen::Vector3d translation_amplitude_m{0.05, 0.08, 0.03};
  double period_s = 12;  ///< of the slowest component; the others are faster by 1.3, 1.7...
  std::vector<PersonPokeSpec> pokes;  ///< in time order; a poke due while the hand is busy waits
};

/// Everything a scene file holds.
struct SceneSpec {
  TableSpec table;
  std::vector<ObjectSpec> objects;
  PersonSpec person;
  double friction = 0.5;                   ///< table-object friction coefficient
  std::string directory;                   ///< where relative texture paths are resolved
};

/// Parses a scene from JSON text (format: robot_sim/scenes/README.md).
/// `origin` names the text in errors. @throws SceneError.
SceneSpec ParseScene(const std::string& json_text, const std::string& origin);

/// Reads and parses a scene file. @throws SceneError if unreadable or invalid.
SceneSpec LoadScene(const std::string& path);

const char* ObjectKindName(ObjectKind kind);

}  // namespace gazed::sim
