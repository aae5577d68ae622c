#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>

namespace gazed {

/// What the control tick spends on locks. The tick never waits for one: it tries, and when
/// another thread holds it, carries on and exchanges at a later tick (deferred()). This
/// meters the longest a try took and how often one missed: the "perception never holds
/// up the control tick" figure. Thread-safe and lock-free.
class LockWaitMeter {
 public:
  /// Tries `mutex` once, recording how long the try took and whether it missed.
  template <typename Mutex>
  std::unique_lock<Mutex> TryLock(Mutex& mutex) {
    const auto start = std::chrono::steady_clock::now();
    std::unique_lock<Mutex> lock(mutex, std::try_to_lock);
    Record(std::chrono::steady_clock::now() - start, !lock.owns_lock());
    return lock;
  }
  /// Records a try that took `took` (and missed, if `missed`).
  void Record(std::chrono::nanoseconds took, bool missed) {
    const int64_t ns = took.count();
    int64_t longest = longest_ns_.load(std::memory_order_relaxed);
    while (ns > longest && !longest_ns_.compare_exchange_weak(longest, ns, std::memory_order_relaxed)) {
    }
    tries_.fetch_add(1, std::memory_order_relaxed);
    if (missed) deferred_.fetch_add(1, std::memory_order_relaxed);
    if (ns > 100'000) slow_.fetch_add(1, std::memory_order_relaxed);
  }

  double longest_ms() const { return static_cast<double>(longest_ns_.load(std::memory_order_relaxed)) * 1e-6; }
  uint64_t tries() const { return tries_.load(std::memory_order_relaxed); }
  uint64_t deferred() const { return deferred_.load(std::memory_order_relaxed); }
  /// Tries that took over 0.1 ms: a try cannot wait, so these are the thread descheduled
  /// by the OS in the middle of one (a loaded machine), not a lock held against it.
  uint64_t slow() const { return slow_.load(std::memory_order_relaxed); }

 private:
  std::atomic<int64_t> longest_ns_{0};
  std::atomic<uint64_t> tries_{0}, deferred_{0}, slow_{0};
};

}  // namespace gazed
