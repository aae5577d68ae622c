#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace gazed {

/// Something the gaze did, for the event stream.
struct GazeEvent {
  uint64_t count = 0;  ///< 1, 2, 3... in order
  double time_s = 0;   ///< robot clock
  std::string kind;    ///< motion_onset, motion_done, saccade_onset, saccade_done, target_lost, ...
  std::string detail;
};

/// The last 1000 gaze events, added from the control tick and the perception worker and
/// read by streaming handlers. Thread-safe; the lock is held only to copy.
class GazeEvents {
 public:
  void Add(double time_s, std::string kind, std::string detail = "");
  /// Adds `events` (their counts are given here) and empties it, unless a reader holds the
  /// lock this instant: then leaves them for a later try. For the control tick, which
  /// never waits. Returns whether it added them.
  bool TryAdd(std::vector<GazeEvent>* events);
  uint64_t count() const;
  /// The first event kept with count > `after`, waiting until `deadline` at most.
  std::optional<GazeEvent> WaitAfter(uint64_t after, std::chrono::steady_clock::time_point deadline) const;

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  void AddLocked(GazeEvent event);

  std::deque<GazeEvent> events_;
  uint64_t count_ = 0;
};

}  // namespace gazed
