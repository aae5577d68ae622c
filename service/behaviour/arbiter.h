#pragma once

#include <cstdint>
#include <functional>
#include <mutex>
#include <string>

namespace gazed {

/// The robot's single resources (DESIGN.md, "the stage contract").
enum class Resource { kHead, kArms };
const char* ResourceName(Resource resource);

/// Grants the head and the arms to one behaviour at a time. The newest request wins: the
/// behaviour that held the resource is told it lost it. With no behaviour holding the
/// head, attention steers it. Thread-safe.
class Arbiter {
 public:
  /// Grants `resource` to `behaviour` ("look", "poke"), taking it from its holder, whose
  /// `on_preempted` runs on this thread, after the grant and outside the lock. Returns the
  /// grant's id, for Release().
  uint64_t Acquire(Resource resource, std::string behaviour, std::function<void()> on_preempted);
  /// Gives `grant` back. False if it no longer holds the resource (a newer one took it).
  bool Release(Resource resource, uint64_t grant);
  /// The behaviour holding `resource`, "" for none (for the head: attention).
  std::string Holder(Resource resource) const;

 private:
  struct Holding {
    uint64_t grant = 0;  // 0: none
    std::string behaviour;
    std::function<void()> on_preempted;
  };
  Holding& Of(Resource resource) { return resource == Resource::kHead ? head_ : arms_; }

  mutable std::mutex mutex_;
  Holding head_, arms_;
  uint64_t next_grant_ = 1;
};

}  // namespace gazed
