#pragma once

#include <string>
#include <vector>

namespace gazectl {

/// Median, 99th percentile and maximum of a set of latencies, in ms.
struct LatencySummary {
  size_t count = 0;
  double median_ms = 0, p99_ms = 0, max_ms = 0;
};

/// Summarises `samples_ms` (nearest-rank percentiles); all zero when empty.
LatencySummary Summarise(std::vector<double> samples_ms);

/// "median 0.41 ms, p99 0.93 ms, max 1.20 ms (n=300)".
std::string ToString(const LatencySummary& summary);

}  // namespace gazectl
