#pragma once

#include <condition_variable>
#include <cstdint>
#include <mutex>

namespace gazed {

/// A mutex that hands itself over in the order it was asked for (a ticket lock). A thread
/// that unlocks and locks again goes behind everyone already waiting, which std::mutex
/// does not promise: a loop that holds it almost always would shut the others out.
/// Meets BasicLockable, so std::condition_variable_any waits on it.
class FairMutex {
 public:
  void lock() {
    std::unique_lock<std::mutex> guard(mutex_);
    const uint64_t ticket = next_++;
    turn_.wait(guard, [&] { return serving_ == ticket; });
  }
  void unlock() {
    {
      const std::lock_guard<std::mutex> guard(mutex_);
      ++serving_;
    }
    turn_.notify_all();
  }

 private:
  std::mutex mutex_;
  std::condition_variable turn_;
  uint64_t next_ = 0, serving_ = 0;
};

}  // namespace gazed
