#include "tracking/gaze_link.h"

#include <utility>

namespace gazed::tracking {

void GazeLink::Post(const ControllerCommand& command) {
  const std::lock_guard lock(mutex_);
  pending_.push_back(command);
  ++posted_;
}

ControllerStatus GazeLink::Status(bool* all_applied) const {
  const std::lock_guard lock(mutex_);
  if (all_applied != nullptr) *all_applied = status_.applied == posted_;
  return status_;
}

bool GazeLink::TryTake(std::vector<ControllerCommand>* commands) {
  const std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock()) return false;
  commands->swap(pending_);
  pending_.clear();
  return true;
}

bool GazeLink::TryReport(const ControllerStatus& status) {
  const std::unique_lock lock(mutex_, std::try_to_lock);
  if (!lock.owns_lock()) return false;
  status_ = status;
  return true;
}

void GazeLink::Report(const ControllerStatus& status) {
  const std::lock_guard lock(mutex_);
  status_ = status;
}

GazeControl::GazeControl(const GazeControllerOptions& options, const HeadState& start, GazeLink* link)
    : first_options_(options), controller_(options, start), link_(link), applied_(link->Status(nullptr).applied) {
  link_->Report(StatusOf(controller_, start, applied_));
}

ControllerStatus GazeControl::StatusOf(const GazeController& c, const HeadState& head, uint64_t applied) {
  ControllerStatus s;
  s.applied = applied;
  s.head = head;
  s.mode = c.mode();
  s.mode_since_s = c.mode_since_s();
  s.eyes_done = c.eyes_done();
  s.neck_done = c.neck_done();
  s.failure = c.failure();
  s.fixation_point = c.fixation_point();
  s.eye_trajectory_s = c.options().eye_trajectory_s;
  s.neck_trajectory_s = c.options().neck_trajectory_s;
  s.vor_gain = c.options().vor_gain;
  return s;
}

void GazeControl::Apply(const ControllerCommand& command, const HeadState& state) {
  using Kind = ControllerCommand::Kind;
  switch (command.kind) {
    case Kind::kSaccade: controller_.Saccade(state, command.p_Torso); break;
    case Kind::kFixate: controller_.Fixate(state); break;
    case Kind::kHold: controller_.Hold(state); break;
    case Kind::kHoldPoint: controller_.set_hold_point(command.hold_point); break;
    case Kind::kFeedback: controller_.OnFrame(command.feedback); break;
    case Kind::kTrajectoryTimes: controller_.SetTrajectoryTimes(command.eye_s, command.neck_s); break;
    case Kind::kVorGain: controller_.SetVorGain(command.vor_gain); break;
    case Kind::kReset: controller_ = GazeController(first_options_, state); break;
  }
}

HeadCommand GazeControl::Tick(const HeadState& state) {
  taken_.clear();
  bool exchanged = link_->TryTake(&taken_);
  for (const ControllerCommand& command : taken_) {
    Apply(command, state);
    ++applied_;
  }
  const HeadCommand command = controller_.Update(state);
  exchanged = link_->TryReport(StatusOf(controller_, state, applied_)) && exchanged;
  if (!exchanged) ++deferred_;
  return command;
}

}  // namespace gazed::tracking
