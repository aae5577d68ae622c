#include "service/behaviour/poke_plan.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace gazed {
namespace {

constexpr double kWaypointS = 0.02;
constexpr double kSettleS = 0.2;    // the series-elastic arm catches up with its last waypoint
constexpr double kBehindM = 0.13;   // the flipper comes down this far before the target
constexpr double kThroughM = 0.08;  // and sweeps on this far past it
constexpr double kLiftM = 0.09;     // above the strike, coming and going: over a 7 cm object, not out of reach
constexpr double kBelowFixationM = 0.015;  // the strike runs this far below the fixated point
// Where the tip must be: within 1 cm near the strike point; elsewhere (coming down
// before the target, sweeping on past it) a few cm short still strikes the object.
constexpr double kStrikeToleranceM = 0.01, kApproachToleranceM = 0.04, kStrikeZoneM = 0.03;
constexpr double kReadyForwardM = 0.15;  // in front of the shoulder, short of where a table begins
constexpr auto kRaised = tracking::ReachPosture::kWristRaised;
constexpr double kShortOfTargetM[] = {0, 0.01, 0.02};  // the strike, nearer the shoulder at the edge of reach

class PathBuilder {
 public:
  PathBuilder(const tracking::ArmGeometry& geometry, tracking::ArmSide side, const tracking::ArmAngles& start,
              const Eigen::Vector3d& strike)
      : geometry_(geometry), strike_(strike) {
    path_.side = side;
    path_.time_s.push_back(0);
    path_.q.push_back(start);
  }
  /// The tip along a straight line to `target` in `seconds`, then held kSettleS.
  void Line(const Eigen::Vector3d& target, double seconds, bool must_reach,
            tracking::ReachPosture posture = tracking::ReachPosture::kNearStart) {
    const Eigen::Vector3d start = tracking::FlipperTip(geometry_, path_.side, path_.q.back());
    const int waypoints = std::max(1, static_cast<int>(std::lround(seconds / kWaypointS)));
    for (int i = 1; i <= waypoints; ++i) {
      const Eigen::Vector3d p = start + (target - start) * i / waypoints;
      double error_m = 0;
      const tracking::ArmAngles q = tracking::SolveReach(geometry_, path_.side, p, path_.q.back(), &error_m, posture);
      const double tolerance_m = (p - strike_).norm() < kStrikeZoneM ? kStrikeToleranceM : kApproachToleranceM;
      if (must_reach && error_m > tolerance_m) {
        std::ostringstream why;
        why.precision(2);
        why << std::fixed << "the " << (path_.side == tracking::ArmSide::kLeft ? "left" : "right")
            << " arm cannot reach (" << p.x() << ", " << p.y() << ", " << p.z() << ") m in the torso frame: "
            << "it stays " << error_m * 100 << " cm short";
        throw PokeUnreachable(why.str());
      }
      Add(path_.time_s.back() + seconds / waypoints, q);
    }
    Add(path_.time_s.back() + kSettleS, path_.q.back());
  }
  void Joints(const tracking::ArmAngles& q, double seconds) { Add(path_.time_s.back() + seconds, q); }
  /// Back along `path`'s references from `from_s` to its start, each as long after the one
  /// before as it was on the way out.
  void Retrace(const ArmPath& path, double from_s) {
    const size_t after = static_cast<size_t>(std::upper_bound(path.time_s.begin(), path.time_s.end(), from_s) -
                                             path.time_s.begin());
    double previous_s = from_s;
    for (size_t i = after; i-- > 0;) {
      Add(path_.time_s.back() + std::max(previous_s - path.time_s[i], kWaypointS), path.q[i]);
      previous_s = path.time_s[i];
    }
  }
  double now_s() const { return path_.time_s.back(); }
  ArmPath& path() { return path_; }

 private:
  void Add(double t, const tracking::ArmAngles& q) {
    path_.time_s.push_back(t);
    path_.q.push_back(q);
  }
  const tracking::ArmGeometry& geometry_;
  Eigen::Vector3d strike_;
  ArmPath path_;
};

// The direction the flipper sweeps, in the torso frame, for the arm on side `s` (+1 left).
Eigen::Vector3d SweepDirection(PokeAction action, double s) {
  switch (action) {
    case PokeAction::kSideTap: return {0, -s, 0};  // towards the midline
    case PokeAction::kBackSlap: return {0, s, 0};  // outwards
    case PokeAction::kPullIn: return {-1, 0, 0};
    case PokeAction::kPushAway: return {1, 0, 0};
    case PokeAction::kWatch: throw std::invalid_argument("PlanPoke: watching strikes nothing");
  }
  return {0, -s, 0};
}

}  // namespace

tracking::ArmAngles ArmPath::At(double t_s) const {
  if (q.empty()) return {};
  if (t_s <= 0) return q.front();
  const auto after = std::upper_bound(time_s.begin(), time_s.end(), t_s);
  if (after == time_s.end()) return q.back();
  const size_t i = static_cast<size_t>(after - time_s.begin());
  const double w = (t_s - time_s[i - 1]) / (time_s[i] - time_s[i - 1]);
  tracking::ArmAngles out;
  for (size_t j = 0; j < out.size(); ++j) out[j] = q[i - 1][j] + w * (q[i][j] - q[i - 1][j]);
  return out;
}

namespace {

ArmPath PlanPokeAs(tracking::ReachPosture above_table, const tracking::ArmGeometry& geometry,
                   const Eigen::Vector3d& target_Torso, PokeAction action, const tracking::ArmAngles& rest_left,
                   const tracking::ArmAngles& rest_right) {
  const bool left = target_Torso.y() >= 0;
  const tracking::ArmSide side = left ? tracking::ArmSide::kLeft : tracking::ArmSide::kRight;
  const tracking::ArmAngles& rest = left ? rest_left : rest_right;
  const Eigen::Vector3d d = SweepDirection(action, left ? 1 : -1);
  const Eigen::Vector3d strike(target_Torso.x(), target_Torso.y(), target_Torso.z() - kBelowFixationM);
  const Eigen::Vector3d before = strike - kBehindM * d, through = strike + kThroughM * d, lift(0, 0, kLiftM);
  // Up in front of the shoulder first, short of the table's near edge: a straight line from
  // the hanging arm to above the target would rise through what stands between.
  const Eigen::Vector3d ready(kReadyForwardM, (left ? 1 : -1) * geometry.shoulder_offset_m, before.z() + kLiftM);
  PathBuilder b(geometry, side, rest, strike);
  b.Line(ready, 0.6, true);
  b.Line(before + lift, 0.6, true, above_table);
  b.path().approach_end_s = b.now_s();
  b.Line(before, 0.4, true, above_table);
  b.Joints(b.path().q.back(), 0.3);  // still beside the target: the eye learns the scene with the arm in it
  b.path().sweep_start_s = b.now_s();
  b.path().sweep_from = before;
  b.path().sweep_to = through;
  b.Line(through, 0.8, true, above_table);
  b.path().sweep_end_s = b.now_s();
  b.Line(through + lift, 0.4, false, above_table);
  // Back above where it came down, in the pose it had there, and from there the way it came:
  // the raised wrist cannot fold back in front of the shoulder by reaching alone, which
  // would leave the arm stuck out sideways.
  const ArmPath out = b.path();
  b.Joints(out.At(out.approach_end_s), 0.6);
  b.Retrace(out, out.approach_end_s);
  return std::move(b.path());
}

}  // namespace

ArmPath PlanPoke(const tracking::ArmGeometry& geometry, const Eigen::Vector3d& target_Torso, PokeAction action,
                 const tracking::ArmAngles& rest_left, const tracking::ArmAngles& rest_right) {
  const Eigen::Vector3d shoulder(0, (target_Torso.y() >= 0 ? 1 : -1) * geometry.shoulder_offset_m, target_Torso.z());
  const Eigen::Vector3d inwards = (shoulder - target_Torso).normalized();  // level: z is the target's
  std::optional<PokeUnreachable> first;
  for (const double short_m : kShortOfTargetM) {
    const Eigen::Vector3d strike = target_Torso + short_m * inwards;
    // At the edge of reach the hanging flipper falls short where the flat one does not.
    for (const tracking::ReachPosture posture : {kRaised, tracking::ReachPosture::kNearStart}) {
      try {
        ArmPath path = PlanPokeAs(posture, geometry, strike, action, rest_left, rest_right);
        path.short_of_target_m = short_m;
        return path;
      } catch (const PokeUnreachable& error) {
        if (!first) first = error;
      }
    }
  }
  throw *first;  // what stops the poke at the target itself
}

ArmPath PlanRetract(const tracking::ArmGeometry& geometry, const ArmPath& path, double along_s,
                    const tracking::ArmAngles& now) {
  const Eigen::Vector3d tip = tracking::FlipperTip(geometry, path.side, now);
  PathBuilder b(geometry, path.side, now, tip);
  if (along_s > path.approach_end_s) {
    b.Line(tip + Eigen::Vector3d(0, 0, kLiftM), 0.4, false, kRaised);
    b.Joints(path.At(path.approach_end_s), 0.6);
    along_s = path.approach_end_s;
  }
  b.Retrace(path, along_s);
  return std::move(b.path());
}

}  // namespace gazed
