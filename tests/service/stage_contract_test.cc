// The pieces of the stage contract (DESIGN.md): a worker that keeps only the newest input,
// a mailbox of the latest result, long calls that wait without a thread each, and the
// arbiter of the head and the arms.
#include <atomic>
#include <chrono>
#include <future>
#include <optional>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "service/base/latest_worker.h"
#include "service/base/mailbox.h"
#include "service/behaviour/arbiter.h"
#include "service/behaviour/pending_calls.h"

namespace gazed {
namespace {

using namespace std::chrono_literals;

// Waits (10 s at most) until the worker has put `size` inputs into `seen`.
void WaitForSize(const std::vector<int>& seen, std::mutex& mutex, size_t size) {
  for (int i = 0; i < 10000; ++i) {
    {
      const std::lock_guard lock(mutex);
      if (seen.size() >= size) return;
    }
    std::this_thread::sleep_for(1ms);
  }
}

TEST(LatestWorkerTest, ANewerInputReplacesOneNotYetTakenAndTasksRunBetweenInOrder) {
  std::promise<void> started, release;
  std::shared_future<void> released = release.get_future().share();
  bool first = true;
  std::vector<int> seen;
  std::mutex seen_mutex;
  LatestWorker<int> worker([&](int& input) {
    if (first) {  // busy with the first input while the rest arrive
      first = false;
      started.set_value();
      released.wait();
    }
    const std::lock_guard lock(seen_mutex);
    seen.push_back(input);
  });
  worker.Post(1);
  started.get_future().wait();
  worker.Post(2);
  worker.Post(3);  // 2, not yet taken, gives way
  worker.Run([&] {
    const std::lock_guard lock(seen_mutex);
    seen.push_back(-1);
  });
  release.set_value();
  WaitForSize(seen, seen_mutex, 3);
  const std::lock_guard lock(seen_mutex);
  EXPECT_EQ(seen, (std::vector<int>{1, -1, 3})) << "the task waits for no input; 2 gave way to 3, the newest";
  EXPECT_EQ(worker.dropped(), 1u);
}

TEST(LatestWorkerTest, InStepEveryInputIsWorkedAndPostWaitsForTheOneBefore) {
  std::promise<void> started, release;
  std::shared_future<void> released = release.get_future().share();
  std::atomic<bool> first{true};
  std::vector<int> seen;
  std::mutex seen_mutex;
  LatestWorker<int> worker(
      [&](int& input) {
        if (first.exchange(false)) {
          started.set_value();
          released.wait();
        }
        const std::lock_guard lock(seen_mutex);
        seen.push_back(input);
      },
      /*in_step=*/true);
  worker.Post(1);
  started.get_future().wait();
  std::atomic<bool> second_posted{false};
  std::thread poster([&] {
    worker.Post(2);
    second_posted = true;
    worker.Post(3);
  });
  std::this_thread::sleep_for(50ms);
  EXPECT_FALSE(second_posted) << "Post waits while the input before is being worked";
  release.set_value();
  poster.join();
  WaitForSize(seen, seen_mutex, 3);
  const std::lock_guard lock(seen_mutex);
  EXPECT_EQ(seen, (std::vector<int>{1, 2, 3}));
  EXPECT_EQ(worker.dropped(), 0u);
}

TEST(MailboxTest, NumbersResultsAndWaitsForANewerOne) {
  Mailbox<std::string> box;
  EXPECT_FALSE(box.Latest().has_value());
  EXPECT_FALSE(box.WaitNewer(0, std::chrono::steady_clock::now() + 10ms).has_value());
  box.Put("a");
  box.Put("b");
  ASSERT_TRUE(box.Latest().has_value());
  EXPECT_EQ(box.Latest()->number, 2u);
  EXPECT_EQ(box.Latest()->value, "b");
  std::thread putter([&] {
    std::this_thread::sleep_for(20ms);
    box.Put("c");
  });
  const auto newer = box.WaitNewer(2, std::chrono::steady_clock::now() + 10s);
  putter.join();
  ASSERT_TRUE(newer.has_value());
  EXPECT_EQ(newer->value, "c");
  box.Clear();
  EXPECT_FALSE(box.Latest().has_value());
  box.Put("d");
  EXPECT_EQ(box.Latest()->number, 4u) << "numbers go on after a clear, so a reader's last number stays meaningful";
}

TEST(PendingCallsTest, EachCallEndsOnceByItsConditionItsDeadlineOrACancel) {
  PendingCalls calls;
  std::atomic<bool> condition{false};
  std::promise<PendingCalls::Outcome> reached, late, cancelled;
  std::atomic<int> finishes{0};
  calls.Add(std::chrono::steady_clock::now() + 60s, [&] { return condition.load(); },
            [&](PendingCalls::Outcome o) { ++finishes; reached.set_value(o); });
  calls.Add(std::chrono::steady_clock::now() + 50ms, [] { return false; },
            [&](PendingCalls::Outcome o) { ++finishes; late.set_value(o); });
  const uint64_t third = calls.Add(std::chrono::steady_clock::now() + 60s, [] { return false; },
                                   [&](PendingCalls::Outcome o) { ++finishes; cancelled.set_value(o); });
  EXPECT_TRUE(calls.Cancel(third));
  EXPECT_FALSE(calls.Cancel(third)) << "a call ends once";
  condition = true;
  calls.Notify();
  auto f1 = reached.get_future(), f2 = late.get_future(), f3 = cancelled.get_future();
  ASSERT_EQ(f1.wait_for(10s), std::future_status::ready);
  ASSERT_EQ(f2.wait_for(10s), std::future_status::ready);
  EXPECT_EQ(f1.get(), PendingCalls::Outcome::kReached);
  EXPECT_EQ(f2.get(), PendingCalls::Outcome::kDeadline);
  EXPECT_EQ(f3.get(), PendingCalls::Outcome::kCancelled);
  EXPECT_EQ(finishes, 3);
}

// The shutdown race: a call added just after Close() (a look issued while gazed stops)
// must end then, not at its deadline after the server that waits for it has gone.
TEST(PendingCallsTest, ACallAddedOnceClosedEndsAtOnceAsCancelled) {
  PendingCalls calls;
  std::atomic<int> before{0};
  calls.Add(std::chrono::steady_clock::now() + 60s, [] { return false; },
            [&](PendingCalls::Outcome o) { before = o == PendingCalls::Outcome::kCancelled ? 1 : 2; });
  calls.Close();
  EXPECT_EQ(before, 1);
  std::optional<PendingCalls::Outcome> after;
  EXPECT_EQ(calls.Add(std::chrono::steady_clock::now() + 60s, [] { return true; },
                      [&](PendingCalls::Outcome o) { after = o; }),
            0u);
  ASSERT_TRUE(after.has_value()) << "finished on the adding thread, before Add returned";
  EXPECT_EQ(*after, PendingCalls::Outcome::kCancelled);
}

TEST(ArbiterTest, TheNewestRequestTakesTheResourceAndTheHolderIsTold) {
  Arbiter arbiter;
  EXPECT_EQ(arbiter.Holder(Resource::kHead), "");
  int first_preempted = 0;
  const uint64_t first = arbiter.Acquire(Resource::kHead, "look", [&] { ++first_preempted; });
  EXPECT_EQ(arbiter.Holder(Resource::kHead), "look");
  const uint64_t arms = arbiter.Acquire(Resource::kArms, "poke", [] {});
  EXPECT_EQ(first_preempted, 0) << "the arms are another resource";
  const uint64_t second = arbiter.Acquire(Resource::kHead, "look", [] {});
  EXPECT_EQ(first_preempted, 1);
  EXPECT_FALSE(arbiter.Release(Resource::kHead, first)) << "a grant that was taken gives nothing back";
  EXPECT_EQ(arbiter.Holder(Resource::kHead), "look");
  EXPECT_TRUE(arbiter.Release(Resource::kHead, second));
  EXPECT_EQ(arbiter.Holder(Resource::kHead), "");
  EXPECT_TRUE(arbiter.Release(Resource::kArms, arms));
}

}  // namespace
}  // namespace gazed
