#include "robot_sim/person_hand.h"

#include <algorithm>
#include <cmath>

namespace gazed::sim {

Eigen::Vector3d PersonShoulder(const PersonSpec& person) {
  return person.head_position + Eigen::Vector3d(-0.05, 0.17, -person.head_radii.z() - 0.03);
}

Eigen::Vector3d PersonHandRest(const PersonSpec& person) {
  return PersonShoulder(person) + Eigen::Vector3d(0.06, 0.08, -0.52);
}

HandPath::HandPath(double start_s, const Eigen::Vector3d& start) { knots_.push_back({start_s, start}); }

HandPath& HandPath::Then(const Eigen::Vector3d& point, double seconds) {
  knots_.push_back({knots_.back().t_s + seconds, point});
  return *this;
}

void HandPath::At(double t_s, Eigen::Vector3d* p, Eigen::Vector3d* v) const {
  *v = Eigen::Vector3d::Zero();
  if (knots_.empty()) return;
  if (t_s <= knots_.front().t_s) {
    *p = knots_.front().p;
    return;
  }
  for (size_t i = 1; i < knots_.size(); ++i) {
    const Knot& a = knots_[i - 1];
    const Knot& b = knots_[i];
    if (t_s > b.t_s) continue;
    const double span = b.t_s - a.t_s, u = span > 0 ? (t_s - a.t_s) / span : 1;
    // Smoothstep: no jerk at the knots, where the hand stops.
    *p = a.p + (b.p - a.p) * (3 * u * u - 2 * u * u * u);
    if (span > 0) *v = (b.p - a.p) * (6 * u - 6 * u * u) / span;
    return;
  }
  *p = knots_.back().p;
}

HandPath PlanPersonPoke(const Eigen::Vector3d& hand, const Eigen::Vector3d& rest, const Eigen::Vector3d& object_W,
                        double direction_rad, double table_height_m, double start_s) {
  const Eigen::Vector3d d(std::cos(direction_rad), std::sin(direction_rad), 0);
  const double strike_z = table_height_m + PersonArmGeometry::kHandRadius;
  const Eigen::Vector3d flat(object_W.x(), object_W.y(), strike_z), lift(0, 0, 0.14);
  const Eigen::Vector3d approach = flat - 0.14 * d, through = flat + 0.07 * d;
  HandPath path(start_s, hand);
  path.Then(approach + lift, 1.2).Then(approach, 0.5).Then(approach, 0.3).Then(through, 0.7).Then(through + lift, 0.4).Then(rest, 1.2);
  return path;
}

PersonArmPose PosePersonArm(const Eigen::Vector3d& shoulder, const Eigen::Vector3d& hand) {
  constexpr double a = PersonArmGeometry::kUpperArm, b = PersonArmGeometry::kForearm, kReach = 0.99 * (a + b);
  PersonArmPose pose{shoulder, shoulder, hand};
  Eigen::Vector3d to_hand = hand - shoulder;
  double distance = to_hand.norm();
  if (distance < 1e-6) return pose;
  const Eigen::Vector3d along = to_hand / distance;
  if (distance > kReach) {  // leans in
    pose.shoulder = hand - kReach * along;
    distance = kReach;
  }
  // The elbow in the plane of the arm and "down and out", by the law of cosines.
  Eigen::Vector3d bend = Eigen::Vector3d(0.3, 0.6, -1.0);
  bend -= bend.dot(along) * along;
  if (bend.norm() < 1e-6) bend = Eigen::Vector3d::UnitX() - along.x() * along;
  bend.normalize();
  const double x = (a * a - b * b + distance * distance) / (2 * distance);
  const double h = std::sqrt(std::max(0.0, a * a - x * x));
  pose.elbow = pose.shoulder + x * along + h * bend;
  return pose;
}

}  // namespace gazed::sim
