#include "service/base/rate_meter.h"

#include <gtest/gtest.h>

namespace gazed {
namespace {

constexpr int64_t kMs = 1'000'000;

TEST(RateMeterTest, CountsEventsInTheLastWindow) {
  RateMeter meter(1000 * kMs);
  EXPECT_EQ(meter.RateHz(0), 0);
  for (int i = 0; i < 30; ++i) meter.Record(i * 33 * kMs);
  EXPECT_DOUBLE_EQ(meter.RateHz(990 * kMs), 30);
  EXPECT_DOUBLE_EQ(meter.RateHz(1500 * kMs), 14);  // events at 528..957 ms remain
  EXPECT_DOUBLE_EQ(meter.RateHz(5000 * kMs), 0);
}

}  // namespace
}  // namespace gazed
