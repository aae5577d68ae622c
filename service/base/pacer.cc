#include "service/base/pacer.h"

#include <condition_variable>
#include <mutex>

#include "service/base/demand.h"
#include "service/base/wall_clock.h"

namespace gazed {

Pacer::Pacer(double rate_hz)
    : period_(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
          std::chrono::duration<double>(1.0 / rate_hz))) {
  GAZED_THROW_UNLESS(rate_hz > 0 && rate_hz <= 1e6, "rate_hz " << rate_hz);
}

std::optional<int64_t> Pacer::WaitNextTick(const std::stop_token& stop) {
  using std::chrono::steady_clock;
  const auto now = steady_clock::now();
  if (!next_tick_) {
    next_tick_ = now;
  } else {
    *next_tick_ += period_;
    if (*next_tick_ < now) *next_tick_ += (now - *next_tick_) / period_ * period_;
  }
  std::mutex mutex;
  std::condition_variable_any wake;
  std::unique_lock<std::mutex> lock(mutex);
  wake.wait_until(lock, stop, *next_tick_, [] { return false; });  // wakes early on stop
  if (stop.stop_requested()) return std::nullopt;
  return WallClockNs();
}

}  // namespace gazed
