#include "service/stages/gaze_events.h"

#include <utility>

namespace gazed {
namespace {

constexpr size_t kKeptEvents = 1000;

}  // namespace

void GazeEvents::AddLocked(GazeEvent event) {
  event.count = ++count_;
  events_.push_back(std::move(event));
  if (events_.size() > kKeptEvents) events_.pop_front();
}

void GazeEvents::Add(double time_s, std::string kind, std::string detail) {
  {
    const std::lock_guard lock(mutex_);
    AddLocked({0, time_s, std::move(kind), std::move(detail)});
  }
  changed_.notify_all();
}

bool GazeEvents::TryAdd(std::vector<GazeEvent>* events) {
  {
    const std::unique_lock lock(mutex_, std::try_to_lock);
    if (!lock.owns_lock()) return false;
    for (GazeEvent& event : *events) AddLocked(std::move(event));
  }
  events->clear();
  changed_.notify_all();
  return true;
}

uint64_t GazeEvents::count() const {
  const std::lock_guard lock(mutex_);
  return count_;
}

std::optional<GazeEvent> GazeEvents::WaitAfter(uint64_t after, std::chrono::steady_clock::time_point deadline) const {
  std::unique_lock lock(mutex_);
  changed_.wait_until(lock, deadline, [&] { return count_ > after; });
  // The oldest kept event after `after` (a slow reader may have missed some).
  for (const GazeEvent& e : events_)
    if (e.count > after) return e;
  return std::nullopt;
}

}  // namespace gazed
