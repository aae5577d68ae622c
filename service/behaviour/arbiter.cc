#include "service/behaviour/arbiter.h"

#include <utility>

namespace gazed {

const char* ResourceName(Resource resource) { return resource == Resource::kHead ? "head" : "arms"; }

uint64_t Arbiter::Acquire(Resource resource, std::string behaviour, std::function<void()> on_preempted) {
  std::function<void()> preempted;
  uint64_t grant = 0;
  {
    const std::lock_guard lock(mutex_);
    Holding& holding = Of(resource);
    if (holding.grant != 0) preempted = std::move(holding.on_preempted);
    grant = next_grant_++;
    holding = {grant, std::move(behaviour), std::move(on_preempted)};
  }
  if (preempted) preempted();
  return grant;
}

bool Arbiter::Release(Resource resource, uint64_t grant) {
  const std::lock_guard lock(mutex_);
  Holding& holding = Of(resource);
  if (holding.grant != grant || grant == 0) return false;
  holding = {};
  return true;
}

std::string Arbiter::Holder(Resource resource) const {
  const std::lock_guard lock(mutex_);
  return resource == Resource::kHead ? head_.behaviour : arms_.behaviour;
}

}  // namespace gazed
