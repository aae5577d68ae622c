#include "service/base/event_log.h"

#include <algorithm>

#include "service/base/demand.h"

namespace gazed {
namespace {

int64_t NowUnixNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
}

}  // namespace

EventLog::EventLog(size_t capacity) : capacity_(capacity), incarnation_(std::to_string(NowUnixNs())) {
  GAZED_DEMAND(capacity > 0);
}

uint64_t EventLog::Post(ServiceEvent event) {
  uint64_t sequence = 0;
  {
    const std::lock_guard lock(mutex_);
    sequence = event.sequence = ++latest_;
    event.unix_ns = NowUnixNs();
    events_.push_back(std::move(event));
    if (events_.size() > capacity_) events_.pop_front();
  }
  changed_.notify_all();
  return sequence;
}

std::optional<ServiceEvent> EventLog::WaitAfter(uint64_t after, std::chrono::steady_clock::time_point deadline) const {
  std::unique_lock lock(mutex_);
  if (!changed_.wait_until(lock, deadline, [&] { return latest_ > after; })) return std::nullopt;
  // Sequence numbers are consecutive: the one wanted is found by its offset from the oldest.
  const uint64_t first = events_.front().sequence;
  return events_[static_cast<size_t>(std::max(after + 1, first) - first)];
}

uint64_t EventLog::latest() const {
  const std::lock_guard lock(mutex_);
  return latest_;
}

uint64_t EventLog::oldest() const {
  const std::lock_guard lock(mutex_);
  return events_.empty() ? latest_ + 1 : events_.front().sequence;
}

}  // namespace gazed
