#include "service/behaviour/pending_calls.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace gazed {
namespace {

constexpr auto kBackstop = std::chrono::milliseconds(50);  // a wake-up Notify() lost to a race costs this much

}  // namespace

PendingCalls::PendingCalls() {
  thread_ = std::thread([this] { Run(); });
}

PendingCalls::~PendingCalls() {
  stopping_ = true;
  wake_.notify_one();
  thread_.join();
  Close();
}

void PendingCalls::End(Call& call, Outcome outcome) {
  if (!call.finished.exchange(true)) call.finish(outcome);
}

uint64_t PendingCalls::Add(std::chrono::steady_clock::time_point deadline, Ready ready, Finish finish) {
  auto call = std::make_shared<Call>();
  call->deadline = deadline;
  call->ready = std::move(ready);
  call->finish = std::move(finish);
  uint64_t id = 0;
  {
    const std::lock_guard lock(mutex_);
    if (!closed_) {
      id = next_id_++;
      calls_.emplace(id, call);
    }
  }
  if (id == 0) {
    End(*call, Outcome::kCancelled);
    return 0;
  }
  Notify();
  return id;
}

bool PendingCalls::Cancel(uint64_t id) {
  std::shared_ptr<Call> call;
  {
    const std::lock_guard lock(mutex_);
    const auto found = calls_.find(id);
    if (found == calls_.end()) return false;
    call = found->second;
    calls_.erase(found);
  }
  if (call->finished) return false;
  End(*call, Outcome::kCancelled);
  return true;
}

void PendingCalls::Close() {
  std::map<uint64_t, std::shared_ptr<Call>> calls;
  {
    const std::lock_guard lock(mutex_);
    closed_ = true;
    calls.swap(calls_);
  }
  for (auto& [id, call] : calls) End(*call, Outcome::kCancelled);
}

void PendingCalls::Notify() {
  notified_.store(true, std::memory_order_release);
  wake_.notify_one();
}

void PendingCalls::Run() {
  while (!stopping_) {
    std::vector<std::pair<uint64_t, std::shared_ptr<Call>>> calls;
    auto wake_at = std::chrono::steady_clock::now() + kBackstop;
    {
      std::unique_lock lock(mutex_);
      for (const auto& [id, call] : calls_) wake_at = std::min(wake_at, call->deadline);
      wake_.wait_until(lock, wake_at, [&] { return stopping_ || notified_.exchange(false, std::memory_order_acq_rel); });
      calls.assign(calls_.begin(), calls_.end());
    }
    // Conditions are checked and calls finished with the lock let go: they take locks of their own.
    std::vector<uint64_t> ended;
    const auto now = std::chrono::steady_clock::now();
    for (auto& [id, call] : calls) {
      if (call->finished) {
        ended.push_back(id);
      } else if (call->ready()) {
        End(*call, Outcome::kReached);
        ended.push_back(id);
      } else if (now >= call->deadline) {
        End(*call, Outcome::kDeadline);
        ended.push_back(id);
      }
    }
    const std::lock_guard lock(mutex_);
    for (uint64_t id : ended) calls_.erase(id);
  }
}

}  // namespace gazed
