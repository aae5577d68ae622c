#pragma once

#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "tracking/gaze_geometry.h"

namespace gazed::tracking {

/// Options of Habituation.
struct HabituationOptions {
  /// Angular radius (1 sigma) of the inhibition: a whole toy at arm's length; (0, pi/2).
  double radius_rad = 0.18;
  double build_time_s = 3;    ///< of continuous fixation to reach full inhibition, > 0
  double decay_time_s = 6;    ///< time constant of the decay once the gaze has left, > 0

  /// True if every field is in range; else false naming each offending field, its value
  /// and its range in `error` (if not null).
  bool IsValid(std::string* error) const;
};

/// Habituation (thesis 8.4, after Breazeal and Scassellati): an inhibition that builds up
/// where the robot keeps looking and decays once it looks elsewhere, so it does not stare
/// at one thing forever. Held in the torso frame, so it stays on the place in the world
/// however the eyes move. Not thread-safe.
class Habituation {
 public:
  using Options = HabituationOptions;

  /// @throws std::invalid_argument if !options.IsValid().
  explicit Habituation(const Options& options = {});

  /// `dt_s` more seconds looking along `fixation`: inhibition grows there, decays elsewhere.
  void Update(double dt_s, const GazeDirection& fixation);
  /// Inhibition in [0, 1] along a direction.
  double Level(const GazeDirection& direction) const;
  /// Inhibition seen by an eye, CV_32FC1 in [0, 1].
  cv::Mat Map(const Pinhole& camera, const Eigen::Isometry3d& X_TorsoEye) const;

 private:
  struct Spot {
    GazeDirection direction;
    double level;
  };
  Options options_;
  std::vector<Spot> spots_;
};

}  // namespace gazed::tracking
