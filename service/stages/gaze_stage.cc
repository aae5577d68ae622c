#include "service/stages/gaze_stage.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <iomanip>
#include <future>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "service/base/log.h"
#include "service/dds/dds_messages.h"
#include "service/dds/topics.h"

namespace gazed {
namespace {

using tracking::GazeMode;
using tracking::TrackerState;

constexpr size_t kHistoryTicks = 2000;  // 2 s of 1 kHz control ticks

tracking::HeadState HeadStateOf(const RobotState& state) {
  tracking::HeadState head;
  head.time_s = state.time_s;
  for (int j = 0; j < sim::kHeadJointCount; ++j) head.q[static_cast<size_t>(j)] = state.head[static_cast<size_t>(j)].q_rad;
  head.gyro_rad_s = state.gyro_rad_s;
  return head;
}

tracking::GazeLoop::Options LoopOptions(const GazeStage::Options& stage) {
  tracking::GazeLoop::Options options;
  options.controller.camera = stage.camera;
  options.attention.camera = stage.camera;
  options.identify = stage.identify;
  options.locate = stage.locate;
  return options;
}

/// The attention map as an image people can look at: a heat map, RGB.
cv::Mat HeatMap(const cv::Mat& salience) {
  cv::Mat scaled, colour, rgb;
  double max = 0;
  cv::minMaxLoc(salience, nullptr, &max);
  salience.convertTo(scaled, CV_8U, max > 0 ? 255.0 / max : 0.0);
  cv::applyColorMap(scaled, colour, cv::COLORMAP_JET);
  cv::cvtColor(colour, rgb, cv::COLOR_BGR2RGB);
  return rgb;
}

}  // namespace

bool GazeStage::Options::IsValid(std::string* error) const {
  std::ostringstream out;
  if (camera.width < 1 || camera.height < 1) out << "camera size " << camera.width << "x" << camera.height << " is empty; ";
  if (!(camera.fx > 0 && camera.fy > 0 && std::isfinite(camera.fx) && std::isfinite(camera.fy)))
    out << "camera focal lengths " << camera.fx << ", " << camera.fy << " are not positive; ";
  if (!std::isfinite(camera.cx) || !std::isfinite(camera.cy)) out << "camera principal point is not finite; ";
  if (egomap_path.empty()) out << "egomap_path is empty (a file, or :memory:); ";
  std::string text = out.str();
  if (text.empty()) return true;
  if (error != nullptr) *error = text.substr(0, text.size() - 2);
  return false;
}

namespace {

const GazeStage::Options& Checked(const GazeStage::Options& options) {
  if (std::string why; !options.IsValid(&why)) throw std::invalid_argument("GazeStage: " + why);
  return options;
}

}  // namespace

GazeStage::GazeStage(Robot& robot, DdsParticipant& dds, const Options& options)
    : robot_(robot),
      options_(Checked(options)),
      loop_options_(LoopOptions(options)),
      egomap_(std::make_unique<tracking::Egomap>(options.egomap_path)),
      state_writer_(dds, kGazeStateTopic, FrameWriterQos()),
      attention_publisher_(dds, ImageTopic(kAttentionCamera), OpticalFrameId("left_eye")) {
  const tracking::HeadState start = HeadStateOf(robot.State());
  history_.push_back(start);
  control_ = std::make_unique<tracking::GazeControl>(loop_options_.controller, start, &link_);
  eye_s_ = loop_options_.controller.eye_trajectory_s;
  neck_s_ = loop_options_.controller.neck_trajectory_s;
  vor_gain_ = loop_options_.controller.vor_gain;
  loop_ = std::make_unique<tracking::GazeLoop>(loop_options_, start, egomap_.get(), &link_);
  worker_ = std::make_unique<LatestWorker<Pair>>([this](Pair& pair) { Perceive(pair); }, options.in_step);
  robot_.SetHeadControl([this](const RobotState& state) { return Control(state); });
}

GazeStage::~GazeStage() {
  robot_.SetHeadControl({});
  worker_.reset();  // stops and joins
}

std::optional<Robot::HeadPositions> GazeStage::Control(const RobotState& state) {
  // Nothing here waits: each shared thing is tried, and what could not be handed over
  // this tick goes at a later one (DESIGN.md, "the stage contract").
  const tracking::HeadState now = HeadStateOf(state);
  unflushed_history_.push_back(now);
  if (const auto lock = control_waits_.TryLock(history_mutex_); lock.owns_lock()) {
    history_.insert(history_.end(), unflushed_history_.begin(), unflushed_history_.end());
    while (history_.size() > kHistoryTicks) history_.pop_front();
    unflushed_history_.clear();
  }
  const tracking::HeadCommand command = control_->Tick(now);
  const uint64_t ticks = ++ticks_;
  if (reset_control_.exchange(false)) moving_ = eyes_moving_ = false;
  if (restart_motion_.exchange(false)) moving_ = false;  // a request's motion is reported even mid-motion
  if (!attention_held_ && now.time_s >= attention_resumes_s_) {
    attention_resumes_s_ = std::numeric_limits<double>::infinity();
    resume_attention_ = true;  // the worker lets attention steer at its next frame
  }
  const bool changed = ReportMotion(control_->controller(), now.time_s);
  if (!unflushed_events_.empty()) {
    const auto start = std::chrono::steady_clock::now();
    const bool added = events_.TryAdd(&unflushed_events_);
    control_waits_.Record(std::chrono::steady_clock::now() - start, !added);
  }
  if (changed || ticks % 10 == 0) Notify();
  if (!hold_still_) {
    still_at_.reset();
    return command.position;
  }
  if (!still_at_) still_at_ = command.position;
  return *still_at_;
}

bool GazeStage::ReportMotion(const tracking::GazeController& c, double time_s) {
  const bool done = c.eyes_done() && c.neck_done();
  if (!eyes_moving_ && c.mode() == GazeMode::kSaccade && !c.eyes_done()) {
    eyes_moving_ = true;
    unflushed_events_.push_back({0, time_s, "saccade_onset", ""});
  } else if (eyes_moving_ && c.eyes_done()) {
    eyes_moving_ = false;
    unflushed_events_.push_back({0, time_s, "saccade_done", ""});
  } else if (eyes_moving_ && c.mode() != GazeMode::kSaccade) {
    eyes_moving_ = false;
    if (c.failure() == tracking::GazeFailure::kSaccadeMissed) {
      unflushed_events_.push_back({0, time_s, "saccade_missed", "the eyes did not land on the target in time"});
    } else {
      unflushed_events_.push_back({0, time_s, "saccade_stopped", "a hold or fixation came before the eyes landed"});
    }
  }
  if (!moving_ && !done) {
    moving_ = moving_now_ = true;
    unflushed_events_.push_back({0, time_s, "motion_onset", ""});
    return true;
  }
  if (moving_ && done) {
    moving_ = moving_now_ = false;
    ++motions_done_;
    unflushed_events_.push_back({0, time_s, "motion_done", ""});
    return true;
  }
  return false;
}

void GazeStage::set_on_progress(std::function<void()> on_progress) {
  const std::lock_guard lock(progress_mutex_);
  on_progress_ = std::move(on_progress);
}

void GazeStage::Notify() {
  // Only ever held long by set_on_progress(); a missed wake-up is made good by the next.
  if (const auto lock = control_waits_.TryLock(progress_mutex_); lock.owns_lock() && on_progress_) on_progress_();
}

tracking::HeadState GazeStage::HeadAt(double time_s) const {
  // The control tick nearest the frame's stamp: joints as they were when it was taken.
  const std::lock_guard lock(history_mutex_);
  const auto later = std::lower_bound(history_.begin(), history_.end(), time_s,
                                      [](const tracking::HeadState& h, double t) { return h.time_s < t; });
  if (later == history_.end()) return history_.back();
  if (later == history_.begin()) return *later;
  const auto earlier = std::prev(later);
  return time_s - earlier->time_s < later->time_s - time_s ? *earlier : *later;
}

tracking::HeadState GazeStage::Now() const {
  const std::lock_guard lock(history_mutex_);
  return history_.back();
}

void GazeStage::OnEyeFrame(sim::Eye eye, const Frame& frame) {
  constexpr size_t kPendingFrames = 4;  // the eyes' loops may drift a few frames apart
  Pair pair;
  {
    const std::lock_guard lock(pair_mutex_);
    const auto e = static_cast<size_t>(eye);
    pending_[e].push_back(frame);
    if (pending_[e].size() > kPendingFrames) pending_[e].pop_front();
    std::deque<Frame>& other = pending_[1 - e];
    const auto match = std::find_if(other.begin(), other.end(), [&](const Frame& f) { return f.stamp_ns == frame.stamp_ns; });
    if (match == other.end()) return;  // wait for the other eye
    pair.frame.left_rgb = (e == 0 ? frame : *match).rgb;
    pair.frame.right_rgb = (e == 0 ? *match : frame).rgb;
    pair.stamp_ns = frame.stamp_ns;
    other.erase(other.begin(), std::next(match));
    pending_[e].clear();
  }
  pair.frame.head = HeadAt(static_cast<double>(pair.stamp_ns) * 1e-9);
  worker_->Post(std::move(pair));
}

void GazeStage::Perceive(Pair& pair) {
  // A pair taken before a sim reset can reach the worker after it: stamped by the old world's
  // clock, it is ahead of the new one, and shows a world that is gone.
  if (after_reset_) {
    if (pair.stamp_ns > static_cast<int64_t>(std::llround(robot_.State().time_s * 1e9))) return;
    after_reset_ = false;
  }
  if (resume_attention_.exchange(false) && !attention_held_) loop_->set_follow_attention(true);
  const tracking::StereoFrame& frame = pair.frame;
  const std::string target = loop_->target();
  const tracking::LoopResult result = loop_->OnFrame(frame);
  // A full disk or a lost file costs the sighting, not the gaze.
  if (result.egomap_error && egomap_failures_++ % 100 == 0) {
    GAZED_LOG(Error) << *result.egomap_error << " (" << egomap_failures_ << " sightings lost so far)";
  }
  const double t = frame.head.time_s;
  if (result.lost) {
    const auto& [id, why] = *result.lost;
    events_.Add(t, "target_lost", id.empty() ? why : id + ": " + why);
  }
  if (result.track.reacquired) events_.Add(t, "target_reacquired", result.target);
  if (result.refixation == tracking::Refixation::kFound) events_.Add(t, "refixation_found", result.target);
  if (result.refixation == tracking::Refixation::kAbsent) events_.Add(t, "refixation_absent", target);
  if (result.social_glance) events_.Add(t, "social_glance", "no face seen for a while: looking for the person");
  if (result.person == tracking::Refixation::kFound) events_.Add(t, "person_found", "a face, tracked as 'person'");
  if (result.person == tracking::Refixation::kAbsent) events_.Add(t, "person_absent", "no face where the person was expected");
  const auto ended = [](tracking::Refixation r) {
    return r != tracking::Refixation::kNone;
  };
  const uint64_t sequence = frames_++;
  const Seen seen{loop_->target(), loop_->tracker().state(), loop_->tracker().pixel()};
  {
    const std::lock_guard lock(seen_mutex_);
    seen_ = seen;
    // For LatestView(): the sources give each frame pixels of its own, so sharing them is safe.
    view_ = GazeView{t, pair.stamp_ns, sequence, frame.left_rgb, frame.right_rgb, {},
                     seen.target, seen.tracker_state, seen.target_px};
    view_salience_ = result.attention.map;
  }
  if (ended(result.refixation) || ended(result.person)) {
    ++searches_done_;
    Notify();
  }
  gaze_msgs::msg::GazeState message = ToGazeStateMessage(SnapshotOf(link_.Status(nullptr), seen), pair.stamp_ns);
  state_writer_.Write(message);
  if (!result.attention.map.empty())
    attention_publisher_.Publish(Frame{HeatMap(result.attention.map), pair.stamp_ns, sequence, std::nullopt});
}

void GazeStage::Reset() {
  const tracking::HeadState start = HeadStateOf(robot_.State());
  {
    const std::lock_guard lock(history_mutex_);
    history_.assign(1, start);
  }
  {
    const std::lock_guard lock(pair_mutex_);
    for (auto& frames : pending_) frames.clear();
  }
  std::promise<void> done;
  worker_->Run([&] {
    loop_ = std::make_unique<tracking::GazeLoop>(loop_options_, start, egomap_.get(), &link_);
    after_reset_ = true;
    loop_->controller().Reset();  // the controller half starts afresh at its next tick
    // Until then (a paused sim has no tick) the gaze reads as the fresh controller's.
    const tracking::GazeController fresh(loop_options_.controller, start);
    link_.Report(tracking::GazeControl::StatusOf(fresh, start, link_.Status(nullptr).applied));
    {
      const std::lock_guard lock(seen_mutex_);
      seen_ = {};
      view_.reset();  // the pairs before the reset show a world that is gone
      view_salience_.release();
    }
    done.set_value();
  });
  done.get_future().wait();  // the worker is between frames: a few milliseconds at most
  reset_control_ = true;
  {
    const tracking::GazeControllerOptions first = loop_options_.controller;
    const std::lock_guard lock(seen_mutex_);
    eye_s_ = first.eye_trajectory_s;
    neck_s_ = first.neck_trajectory_s;
    vor_gain_ = first.vor_gain;
  }
  attention_held_ = false;
  attention_resumes_s_ = std::numeric_limits<double>::infinity();
  events_.Add(start.time_s, "gaze_reset", "the simulation was reset");
}

GazeSnapshot GazeStage::SnapshotOf(const tracking::ControllerStatus& status, const Seen& seen) const {
  const tracking::GazeControllerOptions c = loop_options_.controller;
  GazeSnapshot s;
  s.time_s = status.head.time_s;
  s.q = status.head.q;
  s.mode = status.mode;
  s.eyes_done = status.eyes_done;
  s.neck_done = status.neck_done;
  s.fixation_Torso = status.fixation_point;
  s.gaze = tracking::DirectionOf(tracking::X_TorsoEye(c.geometry, status.head.q, tracking::Side::kLeft).linear().col(2));
  s.target = seen.target;
  s.tracker_state = seen.tracker_state;
  s.target_px = seen.target_px;
  const std::lock_guard lock(seen_mutex_);
  s.eye_trajectory_s = eye_s_;
  s.neck_trajectory_s = neck_s_;
  s.vor_gain = vor_gain_;
  return s;
}

GazeSnapshot GazeStage::Snapshot() const {
  Seen seen;
  {
    const std::lock_guard lock(seen_mutex_);
    seen = seen_;
  }
  return SnapshotOf(link_.Status(nullptr), seen);
}

std::optional<GazeView> GazeStage::LatestView() const {
  std::optional<GazeView> view;
  cv::Mat salience;
  {
    const std::lock_guard lock(seen_mutex_);
    view = view_;
    salience = view_salience_;
  }
  if (view && !salience.empty()) view->attention_rgb = HeatMap(salience);  // drawn outside the lock
  return view;
}

}  // namespace gazed
