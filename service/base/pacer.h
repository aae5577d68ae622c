#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <stop_token>

namespace gazed {

/// Paces a live source at a fixed rate on the steady clock. A source that falls behind
/// skips the ticks it missed instead of bursting to catch up, as a camera drops frames.
class Pacer {
 public:
  /// @pre rate_hz > 0.
  explicit Pacer(double rate_hz);

  /// Sleeps until the next tick. Returns the tick's wall-clock time (ns since the Unix
  /// epoch), or std::nullopt if `stop` was requested first. Not thread-safe.
  std::optional<int64_t> WaitNextTick(const std::stop_token& stop);

 private:
  std::chrono::steady_clock::duration period_;
  std::optional<std::chrono::steady_clock::time_point> next_tick_;
};

}  // namespace gazed
