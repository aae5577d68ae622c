// The one result stream's buffer: numbered in order, bounded, resumable while held.
#include <thread>

#include <gtest/gtest.h>

#include "service/base/event_log.h"

namespace gazed {
namespace {

TEST(EventLogTest, EventsAreNumberedInOrderAndTheOldestGiveWay) {
  EventLog log(3);
  EXPECT_EQ(log.latest(), 0u);
  EXPECT_EQ(log.oldest(), 1u) << "none held yet";
  for (int i = 0; i < 5; ++i) EXPECT_EQ(log.Post({0, 0, 0, "gaze.saccade_onset", "", std::to_string(i), {}}), i + 1u);
  EXPECT_EQ(log.latest(), 5u);
  EXPECT_EQ(log.oldest(), 3u) << "a buffer of 3 holds 3..5";
  const auto soon = std::chrono::steady_clock::now() + std::chrono::milliseconds(10);
  const std::optional<ServiceEvent> next = log.WaitAfter(3, soon);
  ASSERT_TRUE(next);
  EXPECT_EQ(next->sequence, 4u);
  EXPECT_EQ(next->detail, "3");
  EXPECT_GT(next->unix_ns, 0);
  EXPECT_EQ(log.WaitAfter(0, soon)->sequence, 3u) << "one that fell out resumes at the oldest held: a gap";
  EXPECT_FALSE(log.WaitAfter(5, soon)) << "nothing newer before the deadline";
}

TEST(EventLogTest, AWaiterIsWokenByAPostAndEachRunHasItsOwnIncarnation) {
  EventLog log;
  std::thread poster([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    log.Post({0, 0, 1.5, "naming.associated", "objects/2", "'ball'", {{"namings", 1}}});
  });
  const std::optional<ServiceEvent> e = log.WaitAfter(0, std::chrono::steady_clock::now() + std::chrono::seconds(5));
  poster.join();
  ASSERT_TRUE(e);
  EXPECT_EQ(e->object, "objects/2");
  ASSERT_EQ(e->values.size(), 1u);
  EXPECT_EQ(e->values[0].second, 1);
  std::this_thread::sleep_for(std::chrono::microseconds(10));
  EXPECT_NE(EventLog().incarnation(), log.incarnation());
}

}  // namespace
}  // namespace gazed
