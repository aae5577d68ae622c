#include "service/behaviour/look_behaviour.h"

#include <atomic>
#include <memory>
#include <mutex>
#include <utility>

namespace gazed {
namespace {

constexpr uint64_t kSettleTicks = 100;  // a look that needs no motion is done after this many ticks
// A search that has ended is done after this many ticks even if the head has not settled:
// a head that never counts as settled (seen in CI, cause not known) must not hold the look.
constexpr uint64_t kSearchSettleTicks = 2000;
constexpr double kAttentionHoldS = 2.0;  // after a look, attention waits this long before steering again

GazeRequestError ShuttingDown() { return {GazeRequestError::Code::kShuttingDown, "gazed is shutting down"}; }

}  // namespace

struct LookBehaviour::Call {
  bool searches = false;  // for an egomap entry or the person: done when the search has ended
  std::chrono::steady_clock::time_point deadline;
  Done done;
  uint64_t grant = 0;
  std::mutex mutex;
  bool preempted = false;
  uint64_t pending = 0;  // its id in calls_, once issued
  std::atomic<bool> ended{false};
};

LookBehaviour::LookBehaviour(GazeStage& gaze, Arbiter& arbiter) : gaze_(gaze), arbiter_(arbiter) {
  gaze_.set_on_progress([this] { calls_.Notify(); });
}

LookBehaviour::~LookBehaviour() {
  Stop();
  gaze_.set_on_progress({});
}

void LookBehaviour::Stop() {
  stopping_ = true;
  calls_.Close();
}

void LookBehaviour::Look(const LookTarget& target, std::chrono::steady_clock::time_point deadline, Done done) {
  gaze_.CheckLook(target);  // throws before anything moves or is taken
  if (stopping_) throw ShuttingDown();
  auto call = std::make_shared<Call>();
  call->searches = std::holds_alternative<std::string>(target) || std::holds_alternative<PersonTarget>(target);
  call->deadline = deadline;
  call->done = std::move(done);
  std::weak_ptr<Call> weak = call;
  call->grant = arbiter_.Acquire(Resource::kHead, "look", [this, weak] {
    const std::shared_ptr<Call> c = weak.lock();
    if (!c) return;
    uint64_t pending = 0;
    {
      const std::lock_guard lock(c->mutex);
      c->preempted = true;
      pending = c->pending;
    }
    if (pending != 0) calls_.Cancel(pending);  // its finish ends the call as superseded
  });
  gaze_.HoldAttention();
  gaze_.StartLook(target, [this, call](const std::optional<GazeRequestError>& error, const LookProgress& at) {
    Issued(call, error, at);
  });
}

void LookBehaviour::Issued(const std::shared_ptr<Call>& call, const std::optional<GazeRequestError>& error,
                           const LookProgress& at) {
  using Code = GazeRequestError::Code;
  const GazeRequestError superseded(Code::kSuperseded, "superseded by a newer request for the head");
  if (error) return End(call, *error);
  auto search_ended_tick = std::make_shared<uint64_t>(0);  // 0: not yet
  const auto ready = [this, searches = call->searches, at, search_ended_tick] {
    const LookProgress now = gaze_.Progress();
    const bool settled = !now.moving && now.ticks > at.ticks + kSettleTicks;
    if (!searches) return now.motions_done > at.motions_done || settled;
    if (now.searches_done <= at.searches_done) return false;
    if (*search_ended_tick == 0) *search_ended_tick = now.ticks;
    return settled || now.ticks > *search_ended_tick + kSearchSettleTicks;
  };
  const auto finish = [this, call, superseded](PendingCalls::Outcome outcome) {
    switch (outcome) {
      case PendingCalls::Outcome::kReached: return End(call, gaze_.Snapshot());
      case PendingCalls::Outcome::kDeadline:
        return End(call, GazeRequestError(Code::kDeadline, "fixation not reached before the deadline (is the simulation "
                                                           "paused? gazectl sim resume)"));
      case PendingCalls::Outcome::kCancelled:
        return End(call, stopping_ ? ShuttingDown() : superseded);
    }
  };
  const std::lock_guard lock(call->mutex);
  if (call->preempted) return End(call, superseded);
  if (stopping_) return End(call, ShuttingDown());
  call->pending = calls_.Add(call->deadline, ready, finish);
}

void LookBehaviour::End(const std::shared_ptr<Call>& call, const Result& result) {
  if (call->ended.exchange(true)) return;
  if (arbiter_.Release(Resource::kHead, call->grant)) gaze_.ResumeAttentionAfter(kAttentionHoldS);
  call->done(result);
}

}  // namespace gazed
