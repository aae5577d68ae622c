#pragma once

#include <cstdint>
#include <mutex>
#include <vector>

#include <Eigen/Core>

#include "tracking/gaze_controller.h"

namespace gazed::tracking {

/// What the perception half (GazeLoop) asks of the controller half (GazeControl); applied
/// at the next control tick, in the order posted, from that tick's head state.
struct ControllerCommand {
  enum class Kind { kSaccade, kFixate, kHold, kHoldPoint, kFeedback, kTrajectoryTimes, kVorGain,
                    kReset };  ///< kReset: a new controller with the first options, holding the head as it is
  Kind kind = Kind::kHold;
  Eigen::Vector3d p_Torso = Eigen::Vector3d::Zero();  ///< kSaccade: where to
  bool hold_point = false;                            ///< kHoldPoint
  VisualFeedback feedback;                            ///< kFeedback: one frame's
  double eye_s = 0, neck_s = 0;                       ///< kTrajectoryTimes
  double vor_gain = 0;                                ///< kVorGain
};

/// The controller half as of its last control tick.
struct ControllerStatus {
  uint64_t applied = 0;  ///< commands applied so far
  HeadState head;        ///< as measured at that tick
  GazeMode mode = GazeMode::kHold;
  double mode_since_s = 0;
  bool eyes_done = true, neck_done = true;
  GazeFailure failure = GazeFailure::kNone;
  Eigen::Vector3d fixation_point = Eigen::Vector3d::Zero();
  double eye_trajectory_s = 0, neck_trajectory_s = 0, vor_gain = 0;
};

/// Where the two halves of the gaze meet, so that perception (at frame rate, milliseconds
/// a frame) never holds up the control tick (1 kHz): each side holds the lock only to
/// copy commands or the status. Thread-safe.
class GazeLink {
 public:
  /// Perception half: queues a command.
  void Post(const ControllerCommand& command);
  /// Perception half: the latest status, and whether it already reflects every command
  /// posted (if not, the poster knows better what the controller is about to do).
  ControllerStatus Status(bool* all_applied) const;

  /// Control tick: moves the commands posted since the last take, oldest first, into
  /// `commands`, unless the perception half holds the lock this instant; then returns
  /// false at once (the commands wait for the next tick): the tick never waits.
  bool TryTake(std::vector<ControllerCommand>* commands);
  /// Control tick: the status after the tick, unless the lock is held (as for TryTake).
  bool TryReport(const ControllerStatus& status);
  /// The status, waiting for the lock: for whoever is not the control tick.
  void Report(const ControllerStatus& status);

 private:
  mutable std::mutex mutex_;
  std::vector<ControllerCommand> pending_;
  uint64_t posted_ = 0;
  ControllerStatus status_;
};

/// The controller half of the gaze: the GazeController at the control rate, driven by the
/// commands the perception half posts on a GazeLink. Not thread-safe: one control thread.
class GazeControl {
 public:
  /// Holds `start` and reports that on `link`, which must outlive it: make it before the
  /// perception half that posts on the link.
  /// @throws std::invalid_argument if !options.IsValid().
  GazeControl(const GazeControllerOptions& options, const HeadState& start, GazeLink* link);

  /// One control tick: applies the commands posted since the last, then the controller's
  /// update; reports the status. Never waits on the link: when the perception half holds
  /// its lock, the exchange waits for a later tick (counted by deferred()). Returns the
  /// head joint commands.
  HeadCommand Tick(const HeadState& state);
  /// Ticks whose exchange with the link waited for a later tick.
  uint64_t deferred() const { return deferred_; }

  const GazeController& controller() const { return controller_; }

  /// The status of a controller that holds `start` with `options`.
  static ControllerStatus StatusOf(const GazeController& controller, const HeadState& head, uint64_t applied);

 private:
  void Apply(const ControllerCommand& command, const HeadState& state);

  GazeControllerOptions first_options_;  // what kReset goes back to
  GazeController controller_;
  GazeLink* link_;
  uint64_t applied_ = 0;
  uint64_t deferred_ = 0;
  std::vector<ControllerCommand> taken_;  // reused: no allocation on the tick
};

}  // namespace gazed::tracking
