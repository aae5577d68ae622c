#pragma once

#include <cstdint>
#include <deque>

namespace gazed {

/// Events per second over a sliding window, from event times given by the caller.
/// Not thread-safe.
class RateMeter {
 public:
  /// @pre window_ns > 0.
  explicit RateMeter(int64_t window_ns = 1'000'000'000) : window_ns_(window_ns) {}

  /// Records one event at `time_ns` (non-decreasing across calls).
  void Record(int64_t time_ns);

  /// Events in (now_ns - window, now_ns], per second; 0 when none.
  double RateHz(int64_t now_ns);

 private:
  void Expire(int64_t now_ns);

  int64_t window_ns_;
  std::deque<int64_t> times_ns_;
};

}  // namespace gazed
