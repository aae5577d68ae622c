#include "service/stages/gaze_stage.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <iomanip>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "service/dds/dds_messages.h"
#include "service/base/log.h"
#include "service/dds/topics.h"

namespace gazed {
namespace {

using tracking::GazeMode;
using tracking::TrackerState;

constexpr size_t kHistoryTicks = 2000;  // 2 s of 1 kHz control ticks
constexpr size_t kKeptEvents = 1000;
constexpr uint64_t kSettleTicks = 100;  // a look that needs no motion is done after this many ticks
constexpr double kRequestHoldS = 2.0;   // after a request, attention waits this long before steering again

tracking::HeadState HeadStateOf(const RobotState& state) {
  tracking::HeadState head;
  head.time_s = state.time_s;
  for (int j = 0; j < sim::kHeadJointCount; ++j) head.q[static_cast<size_t>(j)] = state.head[static_cast<size_t>(j)].q_rad;
  head.gyro_rad_s = state.gyro_rad_s;
  return head;
}

tracking::GazeLoop::Options LoopOptions(const tracking::Pinhole& camera) {
  tracking::GazeLoop::Options options;
  options.controller.camera = camera;
  options.attention.camera = camera;
  return options;
}

double Deg(double rad) { return rad * 180 / M_PI; }

// The number at the end of an id ("target-12" -> 12), or -1.
long IdNumber(const std::string& id) {
  const size_t digits = id.find_last_not_of("0123456789") + 1;
  return digits < id.size() && id.size() - digits <= 9 ? std::stol(id.substr(digits)) : -1;
}

/// NOT_FOUND for an egomap id: names the few known ids nearest it, not all of them.
std::string UnknownEntryMessage(const std::string& id, const std::vector<tracking::EgomapEntry>& entries) {
  constexpr size_t kNamed = 5;
  if (entries.empty()) return "no egomap entry '" + id + "' (the egomap is empty: nothing has been fixated yet)";
  std::vector<std::string> ids;
  for (const auto& e : entries) ids.push_back(e.target);
  const long wanted = IdNumber(id);
  std::sort(ids.begin(), ids.end(), [&](const std::string& a, const std::string& b) {
    return std::make_pair(std::labs(IdNumber(a) - wanted), IdNumber(a)) < std::make_pair(std::labs(IdNumber(b) - wanted), IdNumber(b));
  });
  std::string named;
  for (size_t i = 0; i < std::min(kNamed, ids.size()); ++i) named += (i > 0 ? ", " : "") + ids[i];
  return "no egomap entry '" + id + "' (" + std::to_string(entries.size()) + " entries; nearest: " + named +
         "; gazectl egomap lists them all)";
}

gaze_msgs::msg::GazeState ToGazeStateMessage(const GazeSnapshot& s, int64_t stamp_ns) {
  gaze_msgs::msg::GazeState m;
  m.header().stamp(ToStamp(stamp_ns));
  m.header().frame_id("torso");
  for (int j = 0; j < sim::kHeadJointCount; ++j) {
    m.joint_name().push_back(std::string("head/") + sim::HeadJointName(static_cast<sim::HeadJoint>(j)));
    m.joint_position().push_back(s.q[static_cast<size_t>(j)]);
  }
  m.mode(tracking::GazeModeName(s.mode));
  m.eyes_done(s.eyes_done);
  m.neck_done(s.neck_done);
  m.fixation_x(s.fixation_Torso.x());
  m.fixation_y(s.fixation_Torso.y());
  m.fixation_z(s.fixation_Torso.z());
  m.gaze_azimuth_deg(Deg(s.gaze.azimuth_rad));
  m.gaze_elevation_deg(Deg(s.gaze.elevation_rad));
  m.target(s.target);
  m.tracker_state(tracking::TrackerStateName(s.tracker_state));
  m.target_u(s.target_px.x);
  m.target_v(s.target_px.y);
  return m;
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

GazeStage::GazeStage(Robot& robot, DdsParticipant& dds, const Options& options)
    : robot_(robot),
      options_(options),
      egomap_(std::make_unique<tracking::Egomap>(options.egomap_path)),
      state_writer_(dds, kGazeStateTopic, FrameWriterQos()),
      attention_publisher_(dds, ImageTopic(kAttentionCamera), OpticalFrameId("left_eye")),
      now_(HeadStateOf(robot.State())) {
  loop_ = std::make_unique<tracking::GazeLoop>(LoopOptions(options.camera), now_, egomap_.get());
  worker_ = std::jthread([this](const std::stop_token& stop) {
    while (true) {
      std::pair<tracking::StereoFrame, int64_t> pair;
      {
        std::unique_lock lock(mutex_);
        if (!changed_.wait(lock, stop, [&] { return next_pair_.has_value(); })) return;
        pair = std::move(*next_pair_);
        next_pair_.reset();
      }
      RunLoop(pair.first, pair.second);
    }
  });
  robot_.SetHeadControl([this](const RobotState& state) { return Control(state); });
}

GazeStage::~GazeStage() {
  robot_.SetHeadControl({});
  worker_ = {};  // stops and joins
}

std::optional<Robot::HeadPositions> GazeStage::Control(const RobotState& state) {
  const std::lock_guard lock(mutex_);
  now_ = HeadStateOf(state);
  history_.push_back(now_);
  if (history_.size() > kHistoryTicks) history_.pop_front();
  const tracking::HeadCommand command = loop_->Control(now_);
  ++ticks_;
  if (now_.time_s >= attention_resumes_s_) {
    loop_->set_follow_attention(true);
    attention_resumes_s_ = std::numeric_limits<double>::infinity();
  }
  const tracking::GazeController& c = loop_->controller();
  const bool done = c.eyes_done() && c.neck_done();
  if (!eyes_moving_ && c.mode() == GazeMode::kSaccade && !c.eyes_done()) {
    eyes_moving_ = true;
    AddEvent(now_.time_s, "saccade_onset");
  } else if (eyes_moving_ && c.eyes_done()) {
    eyes_moving_ = false;
    AddEvent(now_.time_s, "saccade_done");
  }
  if (!moving_ && !done) {
    moving_ = true;
    AddEvent(now_.time_s, "motion_onset");
  } else if (moving_ && done) {
    moving_ = false;
    ++motions_done_;
    AddEvent(now_.time_s, "motion_done");
  }
  changed_.notify_all();  // LookAt counts ticks
  return command.position;
}

tracking::HeadState GazeStage::HeadAt(double time_s) const {
  // The control tick nearest the frame's stamp: joints as they were when it was taken.
  if (history_.empty()) return now_;
  const auto later = std::lower_bound(history_.begin(), history_.end(), time_s,
                                      [](const tracking::HeadState& h, double t) { return h.time_s < t; });
  if (later == history_.end()) return history_.back();
  if (later == history_.begin()) return *later;
  const auto earlier = std::prev(later);
  return time_s - earlier->time_s < later->time_s - time_s ? *earlier : *later;
}

void GazeStage::OnEyeFrame(sim::Eye eye, const Frame& frame) {
  constexpr size_t kPendingFrames = 4;  // the eyes' loops may drift a few frames apart
  const std::lock_guard lock(mutex_);
  const auto e = static_cast<size_t>(eye);
  pending_[e].push_back(frame);
  if (pending_[e].size() > kPendingFrames) pending_[e].pop_front();
  std::deque<Frame>& other = pending_[1 - e];
  const auto match = std::find_if(other.begin(), other.end(), [&](const Frame& f) { return f.stamp_ns == frame.stamp_ns; });
  if (match == other.end()) return;  // wait for the other eye
  tracking::StereoFrame stereo;
  stereo.left_rgb = (e == 0 ? frame : *match).rgb;
  stereo.right_rgb = (e == 0 ? *match : frame).rgb;
  stereo.head = HeadAt(static_cast<double>(frame.stamp_ns) * 1e-9);
  other.erase(other.begin(), std::next(match));
  pending_[e].clear();
  next_pair_.emplace(std::move(stereo), frame.stamp_ns);
  changed_.notify_all();
}

void GazeStage::RunLoop(const tracking::StereoFrame& frame, int64_t stamp_ns) {
  GazeSnapshot snapshot;
  cv::Mat salience;
  uint64_t sequence = 0;
  {
    const std::lock_guard lock(mutex_);
    const std::string target = loop_->target();
    tracking::LoopResult result;
    try {
      result = loop_->OnFrame(frame);
    } catch (const tracking::EgomapError& error) {
      // A full disk or a lost file costs the sighting, not the gaze.
      if (egomap_failures_++ % 100 == 0) {
        GAZED_LOG(Error) << error.what() << " (" << egomap_failures_ << " sightings lost so far)";
      }
      return;
    }
    const double t = frame.head.time_s;
    if (result.lost) {
      const auto& [id, why] = *result.lost;
      AddEvent(t, "target_lost", id.empty() ? why : id + ": " + why);
    }
    if (result.track.reacquired) AddEvent(t, "target_reacquired", result.target);
    if (result.refixation == tracking::Refixation::kFound) AddEvent(t, "refixation_found", result.target);
    if (result.refixation == tracking::Refixation::kAbsent) AddEvent(t, "refixation_absent", target);
    if (result.social_glance) AddEvent(t, "social_glance", "no face seen for a while: looking for the person");
    if (result.person == tracking::Refixation::kFound) AddEvent(t, "person_found", "a face, tracked as 'person'");
    if (result.person == tracking::Refixation::kAbsent) AddEvent(t, "person_absent", "no face where the person was expected");
    const auto ended = [](tracking::Refixation r) {
      return r == tracking::Refixation::kFound || r == tracking::Refixation::kAbsent;
    };
    if (ended(result.refixation) || ended(result.person)) ++searches_done_;
    sequence = frames_++;
    snapshot = SnapshotLocked();
    salience = result.attention.map;
    // For LatestView(): the sources give each frame pixels of its own, so sharing them is safe.
    view_ = GazeView{t, stamp_ns, sequence, frame.left_rgb, frame.right_rgb, {},
                     snapshot.target, snapshot.tracker_state, snapshot.target_px};
    view_salience_ = salience;
  }
  gaze_msgs::msg::GazeState message = ToGazeStateMessage(snapshot, stamp_ns);
  state_writer_.Write(message);
  // Drawn outside mutex_: the control tick waits on it.
  if (!salience.empty()) attention_publisher_.Publish(Frame{HeatMap(salience), stamp_ns, sequence, std::nullopt});
}

GazeSnapshot GazeStage::LookAt(const LookTarget& target, std::chrono::steady_clock::time_point deadline) {
  using Code = GazeRequestError::Code;
  std::unique_lock lock(mutex_);
  const tracking::GazeController::Options& c = loop_->controller().options();
  if (const auto* uv = std::get_if<Eigen::Vector2d>(&target)) {
    if (!uv->allFinite() || uv->x() < 0 || uv->y() < 0 || uv->x() > c.camera.width - 1 || uv->y() > c.camera.height - 1) {
      std::ostringstream message;
      message << "pixel (" << uv->x() << ", " << uv->y() << ") is not in the " << c.camera.width << "x"
              << c.camera.height << " image";
      throw GazeRequestError(Code::kInvalid, message.str());
    }
    if (frames_ == 0) throw GazeRequestError(Code::kNotReady, "no frame seen yet: a pixel has nothing to refer to");
    loop_->LookAtPixel(*uv);
    loop_->set_follow_attention(false);
  } else if (const auto* d = std::get_if<tracking::GazeDirection>(&target)) {
    if (!std::isfinite(d->azimuth_rad) || !std::isfinite(d->elevation_rad))
      throw GazeRequestError(Code::kInvalid, "azimuth and elevation must be finite numbers of degrees");
    const Eigen::Vector3d eye = tracking::X_TorsoEye(c.geometry, now_.q, tracking::Side::kLeft).translation();
    if (!loop_->controller().Reachable(now_.q, eye + 20.0 * tracking::UnitVector(*d))) {
      // Elevation is positive up, tilt positive down; the head's own tilt is fixed.
      const double head_tilt = now_.q[static_cast<size_t>(tracking::Joint::kHeadTilt)];
      std::ostringstream message;
      message << std::fixed << std::setprecision(1) << "direction (azimuth " << Deg(d->azimuth_rad) << ", elevation "
              << Deg(d->elevation_rad) << " deg) is out of the head's reach: azimuth within about +-"
              << Deg(c.neck_pan_limit_rad + c.eye_limit_rad) << ", elevation from about "
              << -Deg(c.neck_tilt_limit_rad + head_tilt + c.eye_limit_rad) << " to "
              << Deg(c.neck_tilt_limit_rad - head_tilt + c.eye_limit_rad) << " deg (neck and eyes together)";
      throw GazeRequestError(Code::kUnreachable, message.str());
    }
    loop_->set_follow_attention(false);
    loop_->LookAtDirection(*d);
  } else if (const auto* id = std::get_if<std::string>(&target)) {
    const std::optional<tracking::EgomapEntry> entry = egomap_->Find(*id);
    if (!entry) throw GazeRequestError(Code::kUnknownTarget, UnknownEntryMessage(*id, egomap_->entries()));
    loop_->set_follow_attention(false);
    loop_->Refixate(*entry);
  } else {
    if (frames_ == 0) throw GazeRequestError(Code::kNotReady, "no frame seen yet: nothing to look for a face in");
    loop_->set_follow_attention(false);
    loop_->LookAtPerson();
  }
  // A look for something is over once the search found it or not, and the head is still.
  const bool searches = std::holds_alternative<std::string>(target) || std::holds_alternative<PersonTarget>(target);
  moving_ = false;  // a request starts a motion of its own: its onset is reported even mid-motion
  const uint64_t before = motions_done_, requested_at = ticks_, searched = searches_done_;
  attention_resumes_s_ = std::numeric_limits<double>::infinity();
  const bool reached = changed_.wait_until(lock, deadline, [&] {
    if (searches) return searches_done_ > searched && !moving_ && ticks_ > requested_at + kSettleTicks;
    return motions_done_ > before || (!moving_ && ticks_ > requested_at + kSettleTicks);
  });
  attention_resumes_s_ = now_.time_s + kRequestHoldS;
  if (!reached)
    throw GazeRequestError(Code::kDeadline, "fixation not reached before the deadline (is the simulation paused? "
                                            "gazectl sim resume)");
  return SnapshotLocked();
}

void GazeStage::Reset() {
  const tracking::HeadState start = HeadStateOf(robot_.State());  // before mutex_: Control() holds the robot's lock
  const std::lock_guard lock(mutex_);
  now_ = start;
  history_.clear();
  for (auto& frames : pending_) frames.clear();
  next_pair_.reset();
  view_.reset();  // the pairs before the reset show a world that is gone
  view_salience_.release();
  loop_ = std::make_unique<tracking::GazeLoop>(LoopOptions(options_.camera), now_, egomap_.get());
  moving_ = eyes_moving_ = false;
  attention_resumes_s_ = std::numeric_limits<double>::infinity();
  AddEvent(now_.time_s, "gaze_reset", "the simulation was reset");
}

GazeSnapshot GazeStage::SnapshotLocked() const {
  const tracking::GazeController& c = loop_->controller();
  GazeSnapshot s;
  s.time_s = now_.time_s;
  s.q = now_.q;
  s.mode = c.mode();
  s.eyes_done = c.eyes_done();
  s.neck_done = c.neck_done();
  s.fixation_Torso = c.fixation_point();
  s.gaze = tracking::DirectionOf(
      tracking::X_TorsoEye(c.options().geometry, now_.q, tracking::Side::kLeft).linear().col(2));
  s.target = loop_->target();
  s.tracker_state = loop_->tracker().state();
  s.target_px = loop_->tracker().pixel();
  s.eye_trajectory_s = c.options().eye_trajectory_s;
  s.neck_trajectory_s = c.options().neck_trajectory_s;
  s.vor_gain = c.options().vor_gain;
  return s;
}

GazeSnapshot GazeStage::Snapshot() const {
  const std::lock_guard lock(mutex_);
  return SnapshotLocked();
}

std::optional<GazeView> GazeStage::LatestView() const {
  std::optional<GazeView> view;
  cv::Mat salience;
  {
    const std::lock_guard lock(mutex_);
    view = view_;
    salience = view_salience_;
  }
  if (view && !salience.empty()) view->attention_rgb = HeatMap(salience);  // drawn outside mutex_
  return view;
}

std::vector<tracking::EgomapEntry> GazeStage::EgomapEntries() const {
  const std::lock_guard lock(mutex_);
  return egomap_->entries();
}

void GazeStage::SetParams(std::optional<double> eye_s, std::optional<double> neck_s, std::optional<double> vor_gain) {
  const std::lock_guard lock(mutex_);
  tracking::GazeController& c = loop_->controller();
  if (eye_s || neck_s) c.SetTrajectoryTimes(eye_s.value_or(c.options().eye_trajectory_s),
                                            neck_s.value_or(c.options().neck_trajectory_s));
  if (vor_gain) c.SetVorGain(*vor_gain);
}

void GazeStage::AddEvent(double time_s, std::string kind, std::string detail) {
  events_.push_back({++event_count_, time_s, std::move(kind), std::move(detail)});
  if (events_.size() > kKeptEvents) events_.pop_front();
  changed_.notify_all();
}

uint64_t GazeStage::event_count() const {
  const std::lock_guard lock(mutex_);
  return event_count_;
}

std::optional<GazeEvent> GazeStage::WaitEvent(uint64_t after, std::chrono::steady_clock::time_point deadline) const {
  std::unique_lock lock(mutex_);
  changed_.wait_until(lock, deadline, [&] { return event_count_ > after; });
  if (event_count_ <= after) return std::nullopt;
  // The oldest kept event after `after` (a slow reader may have missed some).
  for (const GazeEvent& e : events_)
    if (e.count > after) return e;
  return std::nullopt;
}

}  // namespace gazed
