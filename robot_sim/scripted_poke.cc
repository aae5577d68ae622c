#include "robot_sim/scripted_poke.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace gazed::sim {
namespace {

ObjectTruth Truth(const SimWorld& world, const std::string& id) {
  for (const ObjectTruth& object : world.objects()) {
    if (object.id == id) return object;
  }
  throw std::invalid_argument("no object '" + id + "' in the scene");
}

// Steps the world in 10 ms pieces, adding the object's motion along and across its axis.
class PathRecorder {
 public:
  PathRecorder(SimWorld& world, std::string id, const std::function<void()>& every_10ms)
      : world_(world), id_(std::move(id)), every_10ms_(every_10ms), last_(Truth(world_, id_)) {}

  void Step(int milliseconds, PokeOutcome* outcome) {
    for (int done = 0; done < milliseconds; done += 10) {
      world_.Step(std::min(10, milliseconds - done));
      const ObjectTruth now = Truth(world_, id_);
      const Eigen::Vector2d moved = (now.X_WorldObject.translation() - last_.X_WorldObject.translation()).head<2>();
      const Eigen::Vector2d axis = now.X_WorldObject.linear().col(0).head<2>().normalized();
      outcome->path_along_m += std::abs(moved.dot(axis));
      outcome->path_across_m += std::abs(moved.dot(Eigen::Vector2d(-axis.y(), axis.x())));
      last_ = now;
      if (every_10ms_) every_10ms_();
    }
  }
  double speed() const { return last_.velocity_W.norm(); }

 private:
  SimWorld& world_;
  std::string id_;
  const std::function<void()>& every_10ms_;
  ObjectTruth last_;
};

// Moves the hand to `target_W` along a straight line in `seconds`: joint targets from
// reaching for points along the line, 20 ms apart (joint-space moves would swing the hand
// through the table).
void MoveHand(SimWorld& world, Arm arm, const Eigen::Vector3d& target_W, double seconds,
              PathRecorder& recorder, PokeOutcome* outcome) {
  const Eigen::Vector3d start = world.hand_position(arm);
  const int waypoints = std::max(1, static_cast<int>(seconds / 0.02));
  for (int i = 1; i <= waypoints; ++i) {
    const auto q = world.SolveArmReach(arm, start + (target_W - start) * i / waypoints);
    for (int j = 0; j < kArmJointCount; ++j) world.SetArmPosition(arm, static_cast<ArmJoint>(j), q[j]);
    recorder.Step(20, outcome);
  }
  recorder.Step(200, outcome);  // let the series-elastic arm catch up with the last waypoint
}

}  // namespace

PokeOutcome ScriptedPoke(SimWorld& world, Arm arm, const std::string& object_id, double direction_rad,
                         const std::function<void()>& every_10ms) {
  const double start_s = world.time_s();
  const Eigen::Vector3d p0 = Truth(world, object_id).X_WorldObject.translation();
  const Eigen::Vector3d d(std::cos(direction_rad), std::sin(direction_rad), 0);
  const double strike_z = world.scene().table.height_m + 0.025;
  const Eigen::Vector3d approach(p0.x() - 0.13 * d.x(), p0.y() - 0.13 * d.y(), strike_z);
  const Eigen::Vector3d lift(0, 0, 0.12);
  PokeOutcome outcome;
  PathRecorder recorder(world, object_id, every_10ms);
  MoveHand(world, arm, approach + lift, 1.0, recorder, &outcome);
  MoveHand(world, arm, approach, 0.4, recorder, &outcome);
  MoveHand(world, arm, p0 + 0.08 * d + Eigen::Vector3d(0, 0, strike_z - p0.z()), 0.8, recorder, &outcome);
  MoveHand(world, arm, approach + lift, 0.4, recorder, &outcome);  // withdraw
  for (int settle = 0; settle < 40 && (settle < 2 || recorder.speed() > 0.002); ++settle) {
    recorder.Step(100, &outcome);
  }
  outcome.displacement_W = (Truth(world, object_id).X_WorldObject.translation() - p0).head<2>();
  outcome.duration_s = world.time_s() - start_s;
  return outcome;
}

}  // namespace gazed::sim
