#pragma once

#include <functional>
#include <string>

#include <Eigen/Core>

#include "robot_sim/sim_world.h"

namespace gazed::sim {

/// What one scripted poke did to the object.
struct PokeOutcome {
  Eigen::Vector2d displacement_W{0, 0};  ///< world x, y, m, from before the poke to rest after
  /// Distance travelled along and across the object's principal axis (object x) as it was
  /// at each moment, summed over 10 ms steps, m: how a tracker that follows the object's
  /// silhouette sees it roll (thesis figure 7-3), even when the strike also turns it.
  double path_along_m = 0, path_across_m = 0;
  double duration_s = 0;                 ///< sim time the poke took
};

/// A side-tap for tests and rolling statistics (thesis 7.3): the flipper comes down beside
/// the object, opposite `direction_rad` (world, about z), sweeps slowly through where the
/// object is, then withdraws; returns once the object is still again. Aims with the
/// simulator's truth: a test tool, never for perception. `every_10ms`, if given, runs
/// after each 10 ms of sim time (to render frames of the poke). @throws
/// std::invalid_argument for an unknown object id.
PokeOutcome ScriptedPoke(SimWorld& world, Arm arm, const std::string& object_id, double direction_rad,
                         const std::function<void()>& every_10ms = {});

}  // namespace gazed::sim
