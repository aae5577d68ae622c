#include "clients/latency_stats.h"

#include <gtest/gtest.h>

namespace gazectl {
namespace {

TEST(LatencyStatsTest, NearestRankPercentiles) {
  std::vector<double> samples;
  for (int i = 100; i >= 1; --i) samples.push_back(i);
  const LatencySummary summary = Summarise(samples);
  EXPECT_EQ(summary.count, 100u);
  EXPECT_EQ(summary.median_ms, 50);
  EXPECT_EQ(summary.p99_ms, 99);
  EXPECT_EQ(summary.max_ms, 100);
  EXPECT_EQ(Summarise({}).count, 0u);
  EXPECT_EQ(Summarise({7}).p99_ms, 7);
}

}  // namespace
}  // namespace gazectl
