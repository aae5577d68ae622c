#include "service/behaviour/poke_behaviour.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <utility>
#include <vector>

#include "service/base/log.h"
#include "service/behaviour/poke_running.h"

namespace gazed {
namespace {

using Clock = std::chrono::steady_clock;

constexpr double kIdleRetryS = 1;  // robot time before idle poking looks again for something within reach
constexpr double kIdleEntryRetryS = 60;  // robot time before idle poking turns again to an egomap entry it tried
// How far a fixation's depth may be from the one the poke will measure: a patch seems
// reachable if the strike reaches this much nearer and farther along the line of sight too.
constexpr double kIdleDepthSlackM = 0.05;

int64_t UnixMs() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch())
      .count();
}

}  // namespace

PokeBehaviour::PokeBehaviour(Robot& robot, GazeStage& gaze, SegmentationStage& segmentation, Arbiter& arbiter,
                             PokeStore& store, const Options& options, Finished on_finished, Staged on_stage)
    : robot_(robot),
      gaze_(gaze),
      segmentation_(segmentation),
      arbiter_(arbiter),
      store_(store),
      options_(options),
      on_finished_(std::move(on_finished)),
      on_stage_(std::move(on_stage)) {
  thread_ = std::jthread([this](const std::stop_token& stop) { Loop(stop); });
}

PokeBehaviour::~PokeBehaviour() {
  Stop();
  thread_.request_stop();
  changed_.notify_all();
  thread_.join();
}

void PokeBehaviour::Stop() {
  const std::lock_guard lock(mutex_);
  stopping_ = true;
  if (running_ && running_->cancelled.empty()) running_->cancelled = "gazed is shutting down";
  changed_.notify_all();
}

PokeRecord PokeBehaviour::Start(const LookTarget& target, PokeAction action, double watch_s, bool idle) {
  gaze_.CheckLook(target);  // throws before anything moves or is taken
  if (const auto* id = std::get_if<std::string>(&target)) {
    const std::vector<tracking::EgomapEntry> entries = gaze_.EgomapEntries();
    if (std::none_of(entries.begin(), entries.end(), [&](const tracking::EgomapEntry& e) { return e.target == *id; })) {
      throw GazeRequestError(GazeRequestError::Code::kUnknownTarget,
                             "no egomap entry '" + *id + "' (gazectl egomap lists them)", "egomap_target");
    }
  }
  const double now_s = robot_.State().time_s;
  std::unique_lock lock(mutex_);
  if (stopping_) throw PokeBusy("gazed is shutting down");
  const bool supersedes = running_ && running_->idle && !idle;  // a request goes before idle poking
  if (supersedes && running_->cancelled.empty()) {
    running_->cancelled = "superseded: a client asked for a poke";
    changed_.notify_all();
  }
  // Either way the poke is over (a client may have seen its end), though its thread may not have let go yet.
  if (supersedes || (running_ && IsFinal(current_->stage))) {
    changed_.wait_for(lock, std::chrono::seconds(10), [&] { return running_ == nullptr; });
  }
  if (running_) {
    throw PokeBusy(current_->id() + " is in flight (" + PokeStageName(current_->stage) +
                   "): wait for it to finish or cancel it (gazectl poke --cancel " + current_->id() + ")");
  }
  PokeRecord record;
  record.number = store_.NextNumber();
  record.action = action;
  record.message = idle ? "idle poking: turning to what attention fixates" : "turning to the target";
  record.started_s = now_s;
  record.created_unix_ms = UnixMs();
  current_ = record;
  ++version_;
  running_ = std::make_shared<Running>();
  running_->number = record.number;
  running_->target = target;
  running_->action = action;
  running_->idle = idle;
  running_->watch_s = action != PokeAction::kWatch ? 0 : watch_s > 0 ? watch_s : options_.watch_s;
  running_->deadline = Clock::now() + std::chrono::milliseconds(std::llround((options_.timeout_s + running_->watch_s) * 1000));
  changed_.notify_all();
  lock.unlock();
  if (on_stage_ && !idle) on_stage_(record);
  return record;
}

std::optional<PokeRecord> PokeBehaviour::Get(uint64_t number, bool with_images) const {
  {
    const std::lock_guard lock(mutex_);
    if (current_ && current_->number == number) return current_;
  }
  return store_.Get(number, with_images);
}

std::vector<PokeRecord> PokeBehaviour::List(uint64_t before, int limit) const { return store_.List(before, limit); }

std::optional<PokeRecord> PokeBehaviour::Cancel(uint64_t number) {
  std::unique_lock lock(mutex_);
  if (!current_ || current_->number != number) {
    lock.unlock();
    return store_.Get(number);
  }
  if (running_ && running_->number == number && running_->cancelled.empty()) {
    running_->cancelled = "cancelled by request";
    changed_.notify_all();
  }
  changed_.wait_for(lock, std::chrono::seconds(10), [&] { return IsFinal(current_->stage); });
  return current_;
}

std::optional<PokeRecord> PokeBehaviour::WaitChange(uint64_t number, uint64_t* version, Clock::time_point deadline) const {
  std::unique_lock lock(mutex_);
  if (!current_ || current_->number != number) {
    lock.unlock();
    std::optional<PokeRecord> stored = store_.Get(number);
    if (stored) *version = 1;
    return stored;
  }
  changed_.wait_until(lock, deadline, [&] {
    return current_->number != number || version_ != *version || IsFinal(current_->stage);
  });
  if (current_->number != number) return store_.Get(number);
  *version = version_;
  return current_;
}

void PokeBehaviour::Update(PokeStage stage, const std::string& message) {
  PokeRecord record;
  bool entered = false;  // a contact seen again is no new stage
  {
    const std::lock_guard lock(mutex_);
    entered = current_->stage != stage;
    current_->stage = stage;
    current_->message = message;
    ++version_;
    if (on_stage_ && entered) record = *current_;
  }
  changed_.notify_all();
  if (on_stage_ && entered) on_stage_(record);
}

// Thesis 3.3: a patch is poked if it "seems reachable (based on disparity and overall robot pose)".
std::optional<PokeAction> PokeBehaviour::IdleActionFor(const Eigen::Vector3d& p_Torso) const {
  const RobotState now = robot_.State();
  const Eigen::Vector3d eye = tracking::X_TorsoEye(options_.head, gaze_.Snapshot().q, tracking::Side::kLeft).translation();
  const Eigen::Vector3d sight = kIdleDepthSlackM * (p_Torso - eye).normalized();
  for (uint64_t i = 0; i < 4; ++i) {
    const auto action = static_cast<PokeAction>((idle_pokes_ + i) % 4);  // the four strikes, not kWatch
    try {
      for (const Eigen::Vector3d& p : {Eigen::Vector3d(p_Torso), Eigen::Vector3d(p_Torso - sight), Eigen::Vector3d(p_Torso + sight)}) {
        PlanPoke(options_.arm, p, action, ArmAnglesOf(now, tracking::ArmSide::kLeft), ArmAnglesOf(now, tracking::ArmSide::kRight));
      }
      return action;
    } catch (const PokeUnreachable&) {
    }
  }
  return std::nullopt;
}

// What attention fixates, if it seems within reach; else the egomap entry within reach
// that idle poking tried longest ago (thesis 3.3: explore where an object is likely to be).
std::optional<PokeBehaviour::IdleTarget> PokeBehaviour::ChooseIdleTarget(double now_s) const {
  const GazeSnapshot gaze = gaze_.Snapshot();
  // A saccade's fixation point is not the target's.
  if (gaze.tracker_state == tracking::TrackerState::kTracking && gaze.target != tracking::kPersonTarget &&
      gaze.mode == tracking::GazeMode::kFixate && gaze.eyes_done && gaze.fixation_Torso.allFinite()) {
    if (const std::optional<PokeAction> action = IdleActionFor(gaze.fixation_Torso)) {
      return IdleTarget{Eigen::Vector2d(gaze.target_px.x, gaze.target_px.y), gaze.target, *action};
    }
  }
  const Eigen::Vector3d& origin = gaze_.egomap().options().origin_Torso;
  std::vector<std::pair<double, tracking::EgomapEntry>> untried;  // robot time last tried (-1: never), entry
  for (tracking::EgomapEntry& entry : gaze_.EgomapEntries()) {
    if (!entry.present || entry.target == tracking::kPersonTarget) continue;
    const auto tried = idle_tried_s_.find(entry.target);
    const double tried_s = tried == idle_tried_s_.end() ? -1 : tried->second;
    if (tried_s <= now_s - kIdleEntryRetryS) untried.emplace_back(tried_s, std::move(entry));
  }
  // Oldest first, so the reach is planned only until one is found.
  std::stable_sort(untried.begin(), untried.end(), [](const auto& l, const auto& r) { return l.first < r.first; });
  for (const auto& [tried_s, entry] : untried) {
    if (const std::optional<PokeAction> action = IdleActionFor(entry.Point(origin))) {
      return IdleTarget{entry.target, entry.target, *action};
    }
  }
  return std::nullopt;
}

void PokeBehaviour::StartIdlePoke() {
  if (options_.idle_every_s <= 0) return;
  const double now_s = robot_.State().time_s;
  {
    const std::lock_guard lock(mutex_);
    if (now_s < idle_after_s_ || stopping_ || running_) return;
  }
  if (!arbiter_.Holder(Resource::kHead).empty() || !arbiter_.Holder(Resource::kArms).empty()) return;
  const std::optional<IdleTarget> chosen = ChooseIdleTarget(now_s);
  try {
    if (!chosen) throw PokeUnreachable("nothing attention fixates or the egomap holds seems within reach");
    const PokeRecord record = Start(chosen->look, chosen->action, 0, true);
    idle_pokes_ = static_cast<uint64_t>(chosen->action) + 1;  // the next in turn after this one
    idle_tried_s_[chosen->name] = now_s;
    GAZED_LOG(Info) << record.id() << ": idle poking " << chosen->name << " with a " << PokeActionName(chosen->action);
  } catch (const std::exception& error) {  // out of reach, or a request got there first
    GAZED_LOG(Debug) << "idle poking: " << error.what();
    const std::lock_guard lock(mutex_);
    idle_after_s_ = now_s + std::min(options_.idle_every_s, kIdleRetryS);
  }
}

void PokeBehaviour::Loop(const std::stop_token& stop) {
  constexpr auto kIdlePoll = std::chrono::milliseconds(100);
  {
    const std::lock_guard lock(mutex_);
    idle_after_s_ = options_.idle_every_s;
  }
  while (true) {
    std::shared_ptr<Running> run;
    {
      std::unique_lock lock(mutex_);
      const auto ready = [&] { return stop.stop_requested() || running_ != nullptr; };
      if (options_.idle_every_s > 0) {
        changed_.wait_for(lock, kIdlePoll, ready);
      } else {
        changed_.wait(lock, ready);
      }
      if (stop.stop_requested()) return;
      run = running_;
    }
    if (!run) {
      StartIdlePoke();
      continue;
    }
    Run(*run);
    const double end_s = robot_.State().time_s;
    {
      const std::lock_guard lock(mutex_);
      running_.reset();
      idle_after_s_ = end_s + options_.idle_every_s;
    }
    changed_.notify_all();
  }
}

}  // namespace gazed
