#pragma once

#include <stdexcept>
#include <vector>

#include <Eigen/Core>

#include "service/behaviour/poke_record.h"
#include "tracking/arm_geometry.h"

namespace gazed {

/// A poke the arm cannot make, with the point it cannot reach and by how much.
class PokeUnreachable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One arm's joint references over time, planned before the arm moves.
struct ArmPath {
  tracking::ArmSide side = tracking::ArmSide::kLeft;
  std::vector<double> time_s;             ///< from the start, increasing, the first 0
  std::vector<tracking::ArmAngles> q;     ///< the references at those times
  double sweep_start_s = 0, sweep_end_s = 0;  ///< the flipper goes through the target
  Eigen::Vector3d sweep_from = Eigen::Vector3d::Zero(), sweep_to = Eigen::Vector3d::Zero();  ///< its tip, torso frame
  /// The approach ends here, the tip above where the sweep begins: the way back retraces it.
  double approach_end_s = 0;
  /// How much nearer the shoulder than the target the sweep runs, m: 0 but at the edge of reach.
  double short_of_target_m = 0;

  /// The references at `t_s` from the start: linear between waypoints, the last after the end.
  tracking::ArmAngles At(double t_s) const;
  double duration_s() const { return time_s.empty() ? 0 : time_s.back(); }
};

/// The sweep of `action` through `target_Torso` (the fixated point), as thesis 7.3's
/// poking: by the arm on the target's side, the flipper comes down beside the target,
/// sweeps slowly through where it is, lifts, goes back above where it came down and from
/// there the way it came to `rest` (that arm's angles now). Straight lines of the flipper's
/// tip, 20 ms waypoints of reaching. Above the table the wrist is raised (the flipper
/// hangs), so that the forearm does not sweep the table about the target; where that falls
/// short at the edge of reach, the whole path is planned again without. A target still
/// just beyond reach is struck up to 2 cm nearer the shoulder: the fixated point is on the
/// object's near surface or, stereo depth being the least sure, past it, and the object
/// reaches on from it.
/// @throws PokeUnreachable if a point of the approach or the sweep is out of the arm's
/// reach (more than 1 cm off near the strike) even so: nothing has moved then.
ArmPath PlanPoke(const tracking::ArmGeometry& geometry, const Eigen::Vector3d& target_Torso, PokeAction action,
                 const tracking::ArmAngles& rest_left, const tracking::ArmAngles& rest_right);

/// Back to rest from `now`, `along_s` into `path` (a PlanPoke path stopped early): during
/// the approach, back the way it came; after it, the flipper lifts, goes above where the
/// sweep began and from there back the way it came.
ArmPath PlanRetract(const tracking::ArmGeometry& geometry, const ArmPath& path, double along_s,
                    const tracking::ArmAngles& now);

}  // namespace gazed
