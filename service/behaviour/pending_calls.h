#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

namespace gazed {

/// Long calls that wait for a condition, without a thread each (DESIGN.md: a gRPC handler
/// never holds a server thread for a long call). One thread checks every pending call's
/// condition when woken (and every 50 ms) and finishes it once the condition holds, at its
/// deadline, or when it is cancelled: exactly one of these, once. Thread-safe.
class PendingCalls {
 public:
  enum class Outcome { kReached, kDeadline, kCancelled };
  using Ready = std::function<bool()>;
  using Finish = std::function<void(Outcome)>;

  PendingCalls();
  /// Closes, then stops the thread.
  ~PendingCalls();

  /// Adds a call; `ready` and `finish` run on the calls' thread (`finish` also on the
  /// thread that cancels it). Returns its id; once closed, finishes it at once as
  /// kCancelled, on this thread, and returns 0.
  uint64_t Add(std::chrono::steady_clock::time_point deadline, Ready ready, Finish finish);
  /// Finishes call `id` as kCancelled; false if it was already finished.
  bool Cancel(uint64_t id);
  /// Finishes every pending call, and every call added from now on, as kCancelled: a call
  /// added while a shutdown closes it cannot outlive the shutdown.
  void Close();
  /// Something a condition reads has changed. Lock-free: the control tick calls it.
  void Notify();

 private:
  struct Call {
    std::chrono::steady_clock::time_point deadline;
    Ready ready;
    Finish finish;
    std::atomic<bool> finished{false};
  };
  static void End(Call& call, Outcome outcome);
  void Run();

  std::mutex mutex_;
  std::condition_variable wake_;  // not _any: its notify takes a lock, and the control tick notifies
  std::atomic<bool> notified_{false}, stopping_{false};
  bool closed_ = false;
  std::map<uint64_t, std::shared_ptr<Call>> calls_;
  uint64_t next_id_ = 1;
  std::thread thread_;  // last
};

}  // namespace gazed
