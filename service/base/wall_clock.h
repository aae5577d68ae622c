#pragma once

#include <chrono>
#include <cstdint>

namespace gazed {

/// ns since the Unix epoch on the system clock: the stamp clock of live sources, and what
/// receivers compare stamps with to measure latency across processes on one host.
inline int64_t WallClockNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace gazed
