#include "tracking/controller_mirror.h"

namespace gazed::tracking {

ControllerMirror::ControllerMirror(const GazeControllerOptions& options, const HeadState& start, GazeLink* link)
    : reach_(options, start), link_(link), status_(GazeControl::StatusOf(reach_, start, 0)) {}

void ControllerMirror::Sync() {
  bool all_applied = false;
  const ControllerStatus latest = link_->Status(&all_applied);
  if (all_applied) {
    status_ = latest;
  } else {
    status_.head = latest.head;
  }
}

void ControllerMirror::Post(ControllerCommand::Kind kind) {
  ControllerCommand command;
  command.kind = kind;
  link_->Post(command);
}

// What GazeController's own Start() does to what perception reads.
void ControllerMirror::Start(GazeMode mode) {
  status_.mode = mode;
  status_.mode_since_s = status_.head.time_s;
  status_.failure = GazeFailure::kNone;
}

void ControllerMirror::Saccade(const Eigen::Vector3d& p_Torso) {
  ControllerCommand command;
  command.kind = ControllerCommand::Kind::kSaccade;
  command.p_Torso = p_Torso;
  link_->Post(command);
  Start(GazeMode::kSaccade);
  status_.fixation_point = p_Torso;
  status_.eyes_done = false;
  status_.neck_done = !options().drive_neck;
}

void ControllerMirror::Fixate() {
  Post(ControllerCommand::Kind::kFixate);
  Start(GazeMode::kFixate);
}

void ControllerMirror::Hold() {
  Post(ControllerCommand::Kind::kHold);
  Start(GazeMode::kHold);
}

void ControllerMirror::set_hold_point(bool hold) {
  ControllerCommand command;
  command.kind = ControllerCommand::Kind::kHoldPoint;
  command.hold_point = hold;
  link_->Post(command);
}

void ControllerMirror::OnFrame(const VisualFeedback& frame) {
  ControllerCommand command;
  command.kind = ControllerCommand::Kind::kFeedback;
  command.feedback = frame;
  link_->Post(command);
}

void ControllerMirror::SetTrajectoryTimes(double eye_s, double neck_s) {
  reach_.SetTrajectoryTimes(eye_s, neck_s);  // throws before anything is posted
  ControllerCommand command;
  command.kind = ControllerCommand::Kind::kTrajectoryTimes;
  command.eye_s = eye_s;
  command.neck_s = neck_s;
  link_->Post(command);
}

void ControllerMirror::SetVorGain(double gain) {
  reach_.SetVorGain(gain);
  ControllerCommand command;
  command.kind = ControllerCommand::Kind::kVorGain;
  command.vor_gain = gain;
  link_->Post(command);
}

void ControllerMirror::Reset() {
  Post(ControllerCommand::Kind::kReset);
  Start(GazeMode::kHold);
  status_.eyes_done = status_.neck_done = true;
}

}  // namespace gazed::tracking
