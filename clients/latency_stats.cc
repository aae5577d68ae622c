#include "clients/latency_stats.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace gazectl {

LatencySummary Summarise(std::vector<double> samples_ms) {
  LatencySummary summary;
  summary.count = samples_ms.size();
  if (samples_ms.empty()) return summary;
  std::sort(samples_ms.begin(), samples_ms.end());
  auto rank = [&](double fraction) {
    const size_t index = static_cast<size_t>(std::ceil(fraction * static_cast<double>(samples_ms.size())));
    return samples_ms[std::clamp<size_t>(index, 1, samples_ms.size()) - 1];
  };
  summary.median_ms = rank(0.5);
  summary.p99_ms = rank(0.99);
  summary.max_ms = samples_ms.back();
  return summary;
}

std::string ToString(const LatencySummary& summary) {
  char text[128];
  std::snprintf(text, sizeof(text), "median %.3f ms, p99 %.3f ms, max %.3f ms (n=%zu)",
                summary.median_ms, summary.p99_ms, summary.max_ms, summary.count);
  return text;
}

}  // namespace gazectl
