#include "tracking/gaze_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/option_checks.h"
#include "common/units.h"
#include "tracking/minimum_jerk.h"

namespace gazed::tracking {
namespace {

// Reachable() allows this much past a limit: a direction at the edge of reach is in it.
constexpr double kReachToleranceRad = Rad(0.1);
constexpr double kRecentringNeckS = 0.75;  // see Update(): the neck recentres the eyes no faster
constexpr double kGoalHistoryS = 0.5;  // frames later than this are compared with the oldest goal

}  // namespace

const char* GazeModeName(GazeMode mode) {
  switch (mode) {
    case GazeMode::kHold: return "hold";
    case GazeMode::kSaccade: return "saccade";
    case GazeMode::kFixate: return "fixate";
  }
  return "?";
}

const char* GazeFailureName(GazeFailure failure) {
  switch (failure) {
    case GazeFailure::kNone: return "none";
    case GazeFailure::kSaccadeMissed: return "the saccade did not land in time";
    case GazeFailure::kHeldAtLimits: return "held at the joint limits";
  }
  return "?";
}

bool GazeControllerOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.Nested("geometry", geometry);
  check.Nested("camera", camera);
  check.Positive("eye_trajectory_s", eye_trajectory_s);
  check.Require(neck_trajectory_s >= eye_trajectory_s && std::isfinite(neck_trajectory_s), "neck_trajectory_s",
                neck_trajectory_s, ">= eye_trajectory_s " + OptionChecks::Text(eye_trajectory_s));
  check.InRange("vor_gain", vor_gain, 0.0, 1.5);
  check.InRange("okr_gain", okr_gain, 0.0, 1.0);
  check.InRange("pursuit_alpha", pursuit_alpha, 0.0, 1.0);
  check.InRange("pursuit_beta", pursuit_beta, 0.0, 1.0);
  check.Positive("fixation_rate_per_s", fixation_rate_per_s);
  check.Positive("vergence_rate_per_s", vergence_rate_per_s);
  check.Positive("eyes_done_rad", eyes_done_rad);
  check.Positive("neck_done_rad", neck_done_rad);
  check.Positive("default_distance_m", default_distance_m);
  check.Positive("eye_limit_rad", eye_limit_rad);
  check.Positive("neck_pan_limit_rad", neck_pan_limit_rad);
  check.Positive("neck_tilt_limit_rad", neck_tilt_limit_rad);
  check.Require(comfort_margin_rad >= 0 && comfort_margin_rad < eye_limit_rad, "comfort_margin_rad",
                comfort_margin_rad, "in [0, eye_limit_rad " + OptionChecks::Text(eye_limit_rad) + ")");
  check.Positive("saccade_late_s", saccade_late_s);
  check.Positive("held_at_limits_s", held_at_limits_s);
  return check.Done(error);  // drive_neck: either way
}

GazeController::GazeController(const Options& options, const HeadState& start) : options_(options) {
  std::string error;
  if (!options.IsValid(&error)) throw std::invalid_argument("gaze controller options: " + error);
  neck_ref_[0] = At(start.q, Joint::kNeckPan);
  neck_ref_[1] = At(start.q, Joint::kNeckTilt);
  head_tilt_ = At(start.q, Joint::kHeadTilt);
  head_roll_ = At(start.q, Joint::kHeadRoll);
  eyes_ref_ = goal_ = EyesOf(start.q);
  Start(GazeMode::kHold, start);
  last_position_ = Command(start, 0).position;
}

void GazeController::SetTrajectoryTimes(double eye_s, double neck_s) {
  Options changed = options_;
  changed.eye_trajectory_s = eye_s;
  changed.neck_trajectory_s = neck_s;
  std::string error;
  if (!changed.IsValid(&error)) throw std::invalid_argument("trajectory times: " + error);
  options_ = changed;
}

void GazeController::SetVorGain(double gain) {
  Options changed = options_;
  changed.vor_gain = gain;
  std::string error;
  if (!changed.IsValid(&error)) throw std::invalid_argument("VOR gain: " + error);
  options_ = changed;
}

GazeController::Eyes GazeController::EyesOf(const JointAngles& q) {
  return {At(q, Joint::kEyeTilt), At(q, Joint::kLeftEyePan), At(q, Joint::kLeftEyePan) - At(q, Joint::kRightEyePan)};
}

GazeController::Eyes GazeController::EyesOf(const EyeAngles& angles) {
  return {angles.tilt, angles.left_pan, angles.left_pan - angles.right_pan};
}

double GazeController::EyeError(const Eyes& a, const Eyes& b) {
  return std::max({std::abs(a.tilt - b.tilt), std::abs(a.pan - b.pan),
                   std::abs((a.pan - a.vergence) - (b.pan - b.vergence))});
}

void GazeController::Start(GazeMode mode, const HeadState& state) {
  mode_ = mode;
  failure_ = GazeFailure::kNone;
  held_since_s_ = -1;
  goal_history_.clear();
  start_time_s_ = last_time_s_ = state.time_s;
  eyes_start_ = eyes_ref_;
  target_rate_.setZero();
  okr_rate_.setZero();
}

void GazeController::Saccade(const HeadState& state, const Eigen::Vector3d& p_Torso) {
  Start(GazeMode::kSaccade, state);
  neck_start_s_ = state.time_s;
  neck_start_[0] = neck_ref_[0];
  neck_start_[1] = neck_ref_[1];
  point_ = p_Torso;
  const std::array<double, 2> neck = OrientNeck(options_.geometry, state.q, p_Torso);
  neck_goal_[0] = options_.drive_neck ? NeckGoal(neck[0], options_.neck_pan_limit_rad) : neck_ref_[0];
  neck_goal_[1] = options_.drive_neck ? NeckGoal(neck[1], options_.neck_tilt_limit_rad) : neck_ref_[1];
  eyes_done_ = false;
  neck_done_ = !options_.drive_neck;
  neck_moving_ = options_.drive_neck;
}

void GazeController::Fixate(const HeadState& state) {
  Start(GazeMode::kFixate, state);
  goal_ = eyes_ref_;
}

void GazeController::Hold(const HeadState& state) { Start(GazeMode::kHold, state); }

double GazeController::NeckGoal(double needed, double limit) const {
  const double margin = options_.comfort_margin_rad, eyes = options_.eye_limit_rad - margin;
  const double comfortable = std::clamp(needed, -(limit - margin), limit - margin);
  if (std::abs(needed - comfortable) <= eyes) return comfortable;
  return std::clamp(needed - std::copysign(eyes, needed), -limit, limit);
}

bool GazeController::Reachable(const JointAngles& q, const Eigen::Vector3d& p_Torso) const {
  const std::array<double, 2> neck = OrientNeck(options_.geometry, q, p_Torso);
  JointAngles x = q;
  At(x, Joint::kNeckPan) = std::clamp(neck[0], -options_.neck_pan_limit_rad, options_.neck_pan_limit_rad);
  At(x, Joint::kNeckTilt) = std::clamp(neck[1], -options_.neck_tilt_limit_rad, options_.neck_tilt_limit_rad);
  At(x, Joint::kEyeTilt) = At(x, Joint::kLeftEyePan) = At(x, Joint::kRightEyePan) = 0;
  const double limit = options_.eye_limit_rad + kReachToleranceRad;
  const EyeAngles eyes = FixateEyes(options_.geometry, x, p_Torso);
  At(x, Joint::kEyeTilt) = eyes.tilt;
  At(x, Joint::kLeftEyePan) = eyes.left_pan;
  const bool in_front = (X_TorsoEye(options_.geometry, x, Side::kLeft).inverse() * p_Torso).z() > 0;
  return in_front && std::abs(eyes.tilt) <= limit && std::abs(eyes.left_pan) <= limit &&
         std::abs(eyes.right_pan) <= limit;
}

Eigen::Vector2d GazeController::VorRate(const HeadState& state) const {
  // The gyro is on the head link; the eye pan axes are tilted with the eyes.
  const Eigen::Vector3d w = Eigen::AngleAxisd(-eyes_ref_.tilt, Eigen::Vector3d::UnitY()) * state.gyro_rad_s;
  return -options_.vor_gain * Eigen::Vector2d(w.y(), w.z());
}

void GazeController::OnFrame(const VisualFeedback& frame) {
  const Pinhole& camera = options_.camera;
  if (mode_ == GazeMode::kHold) {
    // Opto-kinetic response: follow the slip of the whole image to cancel VOR drift.
    okr_rate_ = options_.okr_gain / frame.dt_s *
                Eigen::Vector2d(std::atan(frame.slip_px.y() / camera.fy), -std::atan(frame.slip_px.x() / camera.fx));
    return;
  }
  // A frame taken before this fixation began says nothing about it.
  if (mode_ != GazeMode::kFixate || !frame.target_px || frame.time_s < start_time_s_) return;
  const Eyes at_frame = EyesOf(frame.q);
  const Eigen::Vector2d& uv = *frame.target_px;
  const Eigen::Vector2d measured(at_frame.tilt + std::atan((uv.y() - camera.cy) / camera.fy),
                                 at_frame.pan - std::atan((uv.x() - camera.cx) / camera.fx));
  // Against the goal as it was when the frame was taken: the VOR has moved the goal on
  // since, and a late frame would read that as target motion and feed it back.
  const Eigen::Vector2d residual = measured - GoalAt(frame.time_s);
  goal_.tilt += options_.pursuit_alpha * residual.x();
  goal_.pan += options_.pursuit_alpha * residual.y();
  target_rate_ += options_.pursuit_beta / frame.dt_s * residual;
  Eigen::Vector3d p = X_TorsoEye(options_.geometry, frame.q, Side::kLeft) *
                      (options_.default_distance_m * camera.Ray(uv));
  if (frame.target_Torso) p = *frame.target_Torso;
  goal_.vergence = EyesOf(FixateEyes(options_.geometry, frame.q, p)).vergence;
}

Eigen::Vector2d GazeController::GoalAt(double time_s) const {
  const auto after = std::lower_bound(goal_history_.begin(), goal_history_.end(), time_s,
                                      [](const auto& entry, double t) { return entry.first < t; });
  if (after == goal_history_.end()) return {goal_.tilt, goal_.pan};
  return after->second;
}

HeadCommand GazeController::Update(const HeadState& state) {
  const double dt = std::max(0.0, state.time_s - last_time_s_);
  last_time_s_ = state.time_s;
  const double since = state.time_s - start_time_s_;
  const Eigen::Vector2d vor = VorRate(state);
  if (neck_moving_) {
    // The neck's minimum-jerk trajectory of the last saccade runs on into fixation or a
    // hold (a look with no visual target): stopping it halfway would leave it never done.
    const double since_neck = state.time_s - neck_start_s_;
    const double s_neck = MinimumJerk(since_neck, options_.neck_trajectory_s);
    for (int i = 0; i < 2; ++i) neck_ref_[i] = neck_start_[i] + s_neck * (neck_goal_[i] - neck_start_[i]);
    const double neck_error = std::max(std::abs(At(state.q, Joint::kNeckPan) - neck_goal_[0]),
                                       std::abs(At(state.q, Joint::kNeckTilt) - neck_goal_[1]));
    neck_done_ = since_neck >= options_.neck_trajectory_s && neck_error < options_.neck_done_rad;
    neck_moving_ = !neck_done_ && since_neck < options_.neck_trajectory_s + options_.saccade_late_s;
  }
  if (mode_ == GazeMode::kSaccade) {
    // Eyes go to where the point is from the head as it now is: once there they
    // counter-rotate exactly as the neck moves on.
    const Eyes target = EyesOf(FixateEyes(options_.geometry, state.q, point_));
    const double s_eyes = MinimumJerk(since, options_.eye_trajectory_s);
    eyes_ref_.tilt = eyes_start_.tilt + s_eyes * (target.tilt - eyes_start_.tilt);
    eyes_ref_.pan = eyes_start_.pan + s_eyes * (target.pan - eyes_start_.pan);
    eyes_ref_.vergence = eyes_start_.vergence + s_eyes * (target.vergence - eyes_start_.vergence);
    eyes_done_ = since >= options_.eye_trajectory_s && EyeError(EyesOf(state.q), target) < options_.eyes_done_rad;
    // The eyes have landed: fixation (VOR and vision) holds them while the neck goes on.
    // A target beyond the eyes' range comes within it as the neck turns.
    if (eyes_done_ || since > options_.neck_trajectory_s + options_.saccade_late_s) {
      Start(GazeMode::kFixate, state);
      goal_ = eyes_ref_ = target;
      if (!eyes_done_) failure_ = GazeFailure::kSaccadeMissed;
    }
  } else if (mode_ == GazeMode::kFixate) {
    if (hold_point_) {
      // The VOR alone leaves a few degrees when the head is tilted (pan axes not parallel).
      goal_ = EyesOf(FixateEyes(options_.geometry, state.q, point_));
    } else {
      goal_.tilt += (target_rate_.x() + vor.x()) * dt;
      goal_.pan += (target_rate_.y() + vor.y()) * dt;
    }
    const double k = options_.fixation_rate_per_s * dt;
    eyes_ref_.tilt += (target_rate_.x() + vor.x()) * dt + k * (goal_.tilt - eyes_ref_.tilt);
    eyes_ref_.pan += (target_rate_.y() + vor.y()) * dt + k * (goal_.pan - eyes_ref_.pan);
    eyes_ref_.vergence += options_.vergence_rate_per_s * dt * (goal_.vergence - eyes_ref_.vergence);
    if (options_.drive_neck && !neck_moving_) {
      // The neck turns the head towards where the eyes look; the VOR keeps the eyes on it.
      // No faster than with the default neck time: neck, VOR and eyes form a loop that a
      // quicker neck ref (a short --neck-time) sets swinging, the neck lagging at its top speed.
      const double rate = 3 / std::max(options_.neck_trajectory_s, kRecentringNeckS) * dt;
      const double pan = NeckGoal(neck_ref_[0] + eyes_ref_.pan - 0.5 * eyes_ref_.vergence, options_.neck_pan_limit_rad);
      const double tilt = NeckGoal(neck_ref_[1] + eyes_ref_.tilt, options_.neck_tilt_limit_rad);
      neck_ref_[0] += rate * (pan - neck_ref_[0]);
      neck_ref_[1] += rate * (tilt - neck_ref_[1]);
    }
    // A goal the eyes cannot reach with the neck as far as it goes is given up.
    const double limit = options_.eye_limit_rad;
    const bool beyond = std::abs(goal_.tilt) > limit || std::abs(goal_.pan) > limit ||
                        std::abs(goal_.pan - goal_.vergence) > limit;
    if (!beyond) {
      held_since_s_ = -1;
    } else if (held_since_s_ < 0) {
      held_since_s_ = state.time_s;
    } else if (state.time_s - held_since_s_ > options_.held_at_limits_s && failure_ == GazeFailure::kNone) {
      failure_ = GazeFailure::kHeldAtLimits;
    }
  } else {
    eyes_ref_.tilt += (vor.x() + okr_rate_.x()) * dt;
    eyes_ref_.pan += (vor.y() + okr_rate_.y()) * dt;
  }
  // Late eyes or neck that arrive after all (see eyes_done()): the motion ends then.
  if (mode_ != GazeMode::kSaccade && !eyes_done_) {
    const bool on_goal = mode_ != GazeMode::kFixate || EyeError(eyes_ref_, goal_) < options_.eyes_done_rad;
    eyes_done_ = on_goal && EyeError(EyesOf(state.q), eyes_ref_) < options_.eyes_done_rad;
  }
  if (!neck_moving_ && !neck_done_) {
    neck_done_ = std::max(std::abs(At(state.q, Joint::kNeckPan) - neck_ref_[0]),
                          std::abs(At(state.q, Joint::kNeckTilt) - neck_ref_[1])) < options_.neck_done_rad;
  }
  goal_history_.emplace_back(state.time_s, Eigen::Vector2d(goal_.tilt, goal_.pan));
  while (goal_history_.front().first < state.time_s - kGoalHistoryS) goal_history_.pop_front();
  return Command(state, dt);
}

HeadCommand GazeController::Command(const HeadState& state, double dt_s) {
  if (!options_.drive_neck) {
    neck_ref_[0] = At(state.q, Joint::kNeckPan);
    neck_ref_[1] = At(state.q, Joint::kNeckTilt);
  }
  const double eye_limit = options_.eye_limit_rad;
  HeadCommand command;
  JointAngles& q = command.position;
  At(q, Joint::kNeckPan) = std::clamp(neck_ref_[0], -options_.neck_pan_limit_rad, options_.neck_pan_limit_rad);
  At(q, Joint::kNeckTilt) = std::clamp(neck_ref_[1], -options_.neck_tilt_limit_rad, options_.neck_tilt_limit_rad);
  At(q, Joint::kHeadTilt) = head_tilt_;
  At(q, Joint::kHeadRoll) = head_roll_;
  // The references stay within reach, so nothing winds up against a limit.
  eyes_ref_.tilt = std::clamp(eyes_ref_.tilt, -eye_limit, eye_limit);
  eyes_ref_.pan = std::clamp(eyes_ref_.pan, -eye_limit, eye_limit);
  At(q, Joint::kEyeTilt) = eyes_ref_.tilt;
  At(q, Joint::kLeftEyePan) = eyes_ref_.pan;
  At(q, Joint::kRightEyePan) = std::clamp(eyes_ref_.pan - eyes_ref_.vergence, -eye_limit, eye_limit);
  for (int i = 0; i < kJointCount; ++i) {
    command.velocity[i] = dt_s > 0 ? (q[i] - last_position_[i]) / dt_s : 0;
  }
  last_position_ = q;
  return command;
}

}  // namespace gazed::tracking
