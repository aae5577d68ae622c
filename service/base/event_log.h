#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace gazed {

/// Something the service did or perceived, for the one result stream (gRPC Subscribe).
struct ServiceEvent {
  uint64_t sequence = 0;  ///< 1, 2, 3... in order (given by EventLog::Post)
  int64_t unix_ns = 0;    ///< wall clock when it was posted (given by EventLog::Post)
  double time_s = 0;      ///< robot clock, 0 if it has none
  std::string kind;       ///< "<area>.<what>": gaze.saccade_onset, segmentation.done, naming.named, ...
  std::string object;     ///< what it is about: "pokes/3", "objects/2", "person", "target-4"; "" none
  std::string detail;     ///< in words
  std::vector<std::pair<std::string, double>> values;  ///< its figures by name (area_px, confidence, yaw_deg...)
};

/// The latest events of the service in one sequence, kept in a bounded buffer so a client
/// that reconnects can resume from the last sequence number it saw, as long as it is still
/// held. Numbers start at 1 with each gazed (`incarnation` names the run). Thread-safe; the
/// lock is held only to copy.
class EventLog {
 public:
  /// Keeps the last `capacity` events (> 0).
  explicit EventLog(size_t capacity = 20000);

  /// Adds `event`, numbered and stamped now; returns its sequence number.
  uint64_t Post(ServiceEvent event);
  /// The first event kept with sequence > `after`, waiting until `deadline` at most.
  std::optional<ServiceEvent> WaitAfter(uint64_t after, std::chrono::steady_clock::time_point deadline) const;
  /// The newest sequence number given (0: none yet), and the oldest still held (latest()
  /// + 1 if none is).
  uint64_t latest() const;
  uint64_t oldest() const;
  size_t capacity() const { return capacity_; }
  /// This run of the log: sequence numbers of another run mean nothing here.
  const std::string& incarnation() const { return incarnation_; }

 private:
  const size_t capacity_;
  const std::string incarnation_;
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::deque<ServiceEvent> events_;
  uint64_t latest_ = 0;
};

}  // namespace gazed
