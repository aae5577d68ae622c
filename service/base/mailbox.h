#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <utility>

namespace gazed {

/// A stage's latest result (DESIGN.md, "the stage contract"): the worker puts, anyone
/// reads a copy or waits for a newer one. Each result is numbered 1, 2, 3... so a reader
/// can ask for the one after the last it saw. Thread-safe; the lock is held only to copy.
template <typename T>
class Mailbox {
 public:
  struct Mail {
    uint64_t number = 0;
    T value;
  };

  /// Puts `value` as the next result and wakes the readers waiting.
  void Put(T value) {
    {
      const std::lock_guard lock(mutex_);
      latest_.emplace(Mail{++count_, std::move(value)});
    }
    changed_.notify_all();
  }
  /// Drops the latest result (numbers go on from where they were).
  void Clear() {
    const std::lock_guard lock(mutex_);
    latest_.reset();
  }
  /// The latest result; none before the first.
  std::optional<Mail> Latest() const {
    const std::lock_guard lock(mutex_);
    return latest_;
  }
  /// The latest result once its number is above `after`, waiting until `deadline` at most.
  std::optional<Mail> WaitNewer(uint64_t after, std::chrono::steady_clock::time_point deadline) const {
    std::unique_lock lock(mutex_);
    changed_.wait_until(lock, deadline, [&] { return latest_ && latest_->number > after; });
    if (latest_ && latest_->number > after) return latest_;
    return std::nullopt;
  }

 private:
  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::optional<Mail> latest_;
  uint64_t count_ = 0;
};

}  // namespace gazed
