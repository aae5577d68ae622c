#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <variant>

#include "service/behaviour/arbiter.h"
#include "service/behaviour/pending_calls.h"
#include "service/stages/gaze_stage.h"

namespace gazed {

/// LookAt as a behaviour: takes the head from the arbiter (attention stops steering; an
/// earlier look still on its way ends as superseded), starts the look on the gaze stage,
/// and finishes once the eyes are on the target and the neck has settled (for an egomap
/// entry or the person: once the search has ended and the head is still), or at the
/// deadline. Then the head goes back, and attention steers again 2 s of robot time later.
/// No thread waits meanwhile. Thread-safe.
class LookBehaviour {
 public:
  /// `gaze` and `arbiter` must outlive it.
  LookBehaviour(GazeStage& gaze, Arbiter& arbiter);
  ~LookBehaviour();

  /// Ends the looks on their way and refuses new ones (kShuttingDown): before the server
  /// that waits for their replies stops.
  void Stop();

  using Result = std::variant<GazeSnapshot, GazeRequestError>;
  using Done = std::function<void(const Result&)>;
  /// Starts a look at `target`; `done` runs once, on another thread, with the gaze as the
  /// look ended or why it failed (kDeadline, kSuperseded, kShuttingDown, kNotReady,
  /// kUnknownTarget).
  /// @throws GazeRequestError for a target that is malformed or out of reach; then
  /// nothing moves and `done` never runs.
  void Look(const LookTarget& target, std::chrono::steady_clock::time_point deadline, Done done);

 private:
  struct Call;
  void Issued(const std::shared_ptr<Call>& call, const std::optional<GazeRequestError>& error, const LookProgress& at);
  void End(const std::shared_ptr<Call>& call, const Result& result);

  GazeStage& gaze_;
  Arbiter& arbiter_;
  std::atomic<bool> stopping_{false};
  PendingCalls calls_;  // last: finishes what is pending before the rest goes
};

}  // namespace gazed
