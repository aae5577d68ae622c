#pragma once

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <stop_token>
#include <thread>
#include <utility>

namespace gazed {

/// A stage's worker (DESIGN.md, "the stage contract"): a thread that runs `work` on the
/// newest input posted, where an input not yet taken gives way to a newer one, and runs
/// the tasks posted in between (requests that touch the worker's state), oldest first,
/// before the next input. Nothing is locked while work or a task runs, so posting never
/// waits on perception, unless the worker runs in step: then Post() waits until the input
/// before has been worked, and none is dropped. Thread-safe.
template <typename Input>
class LatestWorker {
 public:
  using Work = std::function<void(Input&)>;

  /// Starts the thread. `in_step`: every input is worked, Post() waiting for the one before.
  explicit LatestWorker(Work work, bool in_step = false) : work_(std::move(work)), in_step_(in_step) {
    thread_ = std::jthread([this](const std::stop_token& stop) { Run(stop); });
  }
  /// Stops and joins; what was posted and not yet run is dropped.
  ~LatestWorker() {
    thread_.request_stop();
    thread_.join();
  }
  LatestWorker(const LatestWorker&) = delete;
  LatestWorker& operator=(const LatestWorker&) = delete;

  /// Hands `input` over; returns at once.
  void Post(Input input) {
    {
      std::unique_lock lock(mutex_);
      if (in_step_) idle_.wait(lock, [&] { return !input_ && !working_; });
      if (input_) ++dropped_;
      input_.emplace(std::move(input));
    }
    wake_.notify_one();
  }
  /// Runs `task` on the worker thread before the next input.
  void Run(std::function<void()> task) {
    {
      const std::lock_guard lock(mutex_);
      tasks_.push_back(std::move(task));
    }
    wake_.notify_one();
  }
  /// Inputs that gave way to a newer one before the worker took them.
  uint64_t dropped() const {
    const std::lock_guard lock(mutex_);
    return dropped_;
  }

 private:
  void Run(const std::stop_token& stop) {
    while (true) {
      std::function<void()> task;
      std::optional<Input> input;
      {
        std::unique_lock lock(mutex_);
        if (!wake_.wait(lock, stop, [&] { return !tasks_.empty() || input_.has_value(); })) return;
        if (!tasks_.empty()) {
          task = std::move(tasks_.front());
          tasks_.pop_front();
        } else {
          input.swap(input_);
          working_ = true;
        }
      }
      if (task) {
        task();
        continue;
      }
      work_(*input);
      {
        const std::lock_guard lock(mutex_);
        working_ = false;
      }
      idle_.notify_all();
    }
  }

  Work work_;
  mutable std::mutex mutex_;
  std::condition_variable_any wake_;
  std::condition_variable_any idle_;  // in step: the input before has been worked
  const bool in_step_;
  bool working_ = false;
  std::optional<Input> input_;
  std::deque<std::function<void()>> tasks_;
  uint64_t dropped_ = 0;
  std::jthread thread_;  // last: started when the rest is ready
};

}  // namespace gazed
