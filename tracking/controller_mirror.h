#pragma once

#include <Eigen/Core>

#include "tracking/gaze_controller.h"
#include "tracking/gaze_link.h"

namespace gazed::tracking {

/// The gaze controller as the perception half sees it from across a GazeLink: the
/// controller's last status, plus what the commands posted since will make of it (a
/// saccade posted is in flight for perception at once, as it was when both halves ran on
/// one thread). Commands are posted, never applied here. Not thread-safe: one perception thread.
class ControllerMirror {
 public:
  /// Starts as a controller holding `start` would; posts on `link`, which must outlive it.
  /// @throws std::invalid_argument if !options.IsValid().
  ControllerMirror(const GazeControllerOptions& options, const HeadState& start, GazeLink* link);

  /// Takes the controller's latest status, unless commands posted since are still to be
  /// applied (then only its head state).
  void Sync();
  /// The head at the controller's last tick.
  const HeadState& head() const { return status_.head; }

  void Saccade(const Eigen::Vector3d& p_Torso);
  void Fixate();
  void Hold();
  void set_hold_point(bool hold);
  void OnFrame(const VisualFeedback& frame);
  /// @throws std::invalid_argument naming the value if out of range; nothing is posted then.
  void SetTrajectoryTimes(double eye_s, double neck_s);
  void SetVorGain(double gain);
  /// Starts the controller afresh from the head as it is at its next tick.
  void Reset();

  /// GazeController::Reachable with these options.
  bool Reachable(const JointAngles& q, const Eigen::Vector3d& p_Torso) const { return reach_.Reachable(q, p_Torso); }
  const GazeControllerOptions& options() const { return reach_.options(); }
  GazeMode mode() const { return status_.mode; }
  double mode_since_s() const { return status_.mode_since_s; }
  bool eyes_done() const { return status_.eyes_done; }
  bool neck_done() const { return status_.neck_done; }
  GazeFailure failure() const { return status_.failure; }
  const Eigen::Vector3d& fixation_point() const { return status_.fixation_point; }

 private:
  void Post(ControllerCommand::Kind kind);
  void Start(GazeMode mode);

  GazeController reach_;  // never driven: the options and Reachable()
  GazeLink* link_;
  ControllerStatus status_;
};

}  // namespace gazed::tracking
