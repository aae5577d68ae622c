#pragma once

#include <vector>

#include <Eigen/Geometry>

#include "robot_sim/scene.h"

namespace gazed::sim {

/// The person's right arm: shoulder to wrist in two segments, the hand beyond (metres).
struct PersonArmGeometry {
  static constexpr double kUpperArm = 0.36, kForearm = 0.40;  ///< shoulder-elbow, elbow-hand centre
  static constexpr double kHandMass = 0.4;                    ///< kg
  static constexpr double kHandRadius = 0.035;                ///< of its contact sphere
};

/// Where the person's right shoulder is when upright: on the torso's top, to the person's
/// right (world +y, as the person faces the robot).
Eigen::Vector3d PersonShoulder(const PersonSpec& person);
/// Where the hand hangs at rest: beside the torso, below the table top, out of the robot's view.
Eigen::Vector3d PersonHandRest(const PersonSpec& person);

/// A hand's path in time: straight lines between knots, eased in and out of each.
class HandPath {
 public:
  HandPath() = default;
  /// `start` at `start_s`; then each knot reached `seconds` after the one before.
  HandPath(double start_s, const Eigen::Vector3d& start);
  HandPath& Then(const Eigen::Vector3d& point, double seconds);

  bool empty() const { return knots_.size() < 2; }
  double end_s() const { return knots_.empty() ? 0 : knots_.back().t_s; }
  /// Where the hand should be at `t_s`, and how fast it should be moving (world, m and m/s);
  /// before the start and after the end, at rest at the first or last knot.
  void At(double t_s, Eigen::Vector3d* p, Eigen::Vector3d* v) const;

 private:
  struct Knot {
    double t_s;
    Eigen::Vector3d p;
  };
  std::vector<Knot> knots_;
};

/// A person's poke (thesis 6.4): from `hand` (now, at `start_s`) the hand rises and
/// crosses above the table, comes down 14 cm before `object_W` (its centre), waits a
/// moment, sweeps 7 cm past it towards `direction_rad` (world, about z: 0 away from the
/// robot, pi towards it), lifts and goes back to `rest`. The person sees where the object
/// is: the simulated world's own truth, never the robot's.
HandPath PlanPersonPoke(const Eigen::Vector3d& hand, const Eigen::Vector3d& rest, const Eigen::Vector3d& object_W,
                        double direction_rad, double table_height_m, double start_s);

/// The person's arm as drawn: the shoulder (leaning towards the hand when it is beyond
/// the arm's reach), the elbow (bent down and outwards) and the hand.
struct PersonArmPose {
  Eigen::Vector3d shoulder, elbow, hand;
};
PersonArmPose PosePersonArm(const Eigen::Vector3d& shoulder, const Eigen::Vector3d& hand);

}  // namespace gazed::sim
