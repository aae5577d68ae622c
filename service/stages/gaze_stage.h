#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <variant>
#include <vector>

#include "gaze_msgs/msg/GazeStatePubSubTypes.h"
#include "service/base/frame.h"
#include "service/base/latest_worker.h"
#include "service/base/lock_wait_meter.h"
#include "service/dds/dds_endpoint.h"
#include "service/dds/publishers.h"
#include "service/robot/robot.h"
#include "service/stages/gaze_events.h"
#include "service/stages/gaze_snapshot.h"
#include "tracking/egomap.h"
#include "tracking/gaze_loop.h"

namespace gazed {

/// A request to LookAt that cannot be carried out as asked; `code` says why.
class GazeRequestError : public std::runtime_error {
 public:
  enum class Code { kInvalid, kUnreachable, kUnknownTarget, kNotReady, kDeadline, kSuperseded, kShuttingDown };
  /// `field`: the request field at fault ("pixel", "direction", "egomap_target"), if one is.
  GazeRequestError(Code code, const std::string& message, std::string field = {})
      : std::runtime_error(message), code_(code), field_(std::move(field)) {}
  Code code() const { return code_; }
  const std::string& field() const { return field_; }

 private:
  Code code_;
  std::string field_;
};

/// The latest stereo pair the perception loop processed and what it made of it.
struct GazeView {
  double time_s = 0;      ///< robot clock when the pair was taken
  int64_t stamp_ns = 0;   ///< the pair's stamp
  uint64_t sequence = 0;  ///< pairs processed before it
  cv::Mat left_rgb, right_rgb;  ///< CV_8UC3 RGB, as the eyes took them
  cv::Mat attention_rgb;  ///< the heat map published on rt/gazed/attention/image_raw; empty if none
  std::string target;     ///< "" for none
  tracking::TrackerState tracker_state = tracking::TrackerState::kIdle;
  cv::Point2d target_px;  ///< left image (meaningful while tracking or slipping)
};

/// The person across the table (GazeLoop::LookAtPerson).
struct PersonTarget {};
/// What to look at: a left-eye pixel, a torso-frame direction, an egomap entry's id, or the person.
using LookTarget = std::variant<Eigen::Vector2d, tracking::GazeDirection, std::string, PersonTarget>;

/// Where a request stands, for judging when it is done: counters that only grow.
struct LookProgress {
  uint64_t ticks = 0;          ///< control ticks
  uint64_t motions_done = 0;   ///< motions that came to rest
  uint64_t searches_done = 0;  ///< looks for an egomap entry or the person that ended
  bool moving = false;         ///< the head is in motion now
};

/// The gaze of thesis figure 8-1 in the service, in two halves (DESIGN.md, "the stage
/// contract"): the perception half (attention, tracker, egomap) on the stage's own worker
/// for each stereo pair, and the controller half on the robot's control tick, which meet
/// only through a tracking::GazeLink. No lock is held across perception, so a control
/// tick never waits on a frame. Publishes the gaze state (rt/gazed/gaze_state) and the
/// attention map (rt/gazed/attention/image_raw, a heat map of the left eye) per frame.
/// Requests (StartLook) run on the worker between frames; when they are done is for the
/// caller to judge from Progress(). Thread-safe.
class GazeStage {
 public:
  struct Options {
    tracking::Pinhole camera;  ///< the left eye's (both eyes are alike)
    std::string egomap_path;   ///< a file, or ":memory:"
    /// Perceive every pair, OnEyeFrame() waiting while the one before is perceived: for a
    /// sim in fast or paused mode, whose clock waits for its frames to be taken, so sim
    /// time waits for perception as it would not on a real robot (realtime: pairs perception
    /// has no time for give way to newer ones).
    bool in_step = false;
    /// Names what a fixation is on, for the egomap (tracking::GazeLoopOptions::identify);
    /// empty: every fixation is anonymous.
    tracking::GazeLoopOptions::Identify identify;
    /// Finds a named egomap entry in the left image (tracking::GazeLoopOptions::locate).
    tracking::GazeLoopOptions::Locate locate;

    /// True if every field is in range; else false naming the offending ones.
    bool IsValid(std::string* error) const;
  };

  /// Installs the head controller on `robot` (removed again on destruction); both must
  /// outlive the stage. @throws std::invalid_argument if !options.IsValid(),
  /// tracking::EgomapError for an unusable egomap file and
  /// std::runtime_error if a DDS writer or the face cascade cannot be made.
  GazeStage(Robot& robot, DdsParticipant& dds, const Options& options);
  ~GazeStage();

  /// Frame-loop sink of one eye: a pair with the same stamp goes to the worker (a pair it
  /// has no time for gives way to the next). Returns at once, unless Options::in_step.
  void OnEyeFrame(sim::Eye eye, const Frame& frame);

  /// @throws GazeRequestError for a target that is malformed or out of the head's reach.
  void CheckLook(const LookTarget& target) const;
  /// Turns the gaze to `target` (checked) from the worker. `issued` runs there once the
  /// request is under way, with the progress at that moment (to compare with later), or
  /// with the error that stopped it (not ready, unknown egomap entry).
  using Issued = std::function<void(const std::optional<GazeRequestError>& error, const LookProgress& at)>;
  void StartLook(const LookTarget& target, Issued issued);
  LookProgress Progress() const;
  /// Called from the control tick when a motion starts or ends and every 10 ticks, and
  /// from the worker when a search ends: it must only wake someone. Empty: none.
  void set_on_progress(std::function<void()> on_progress);

  /// Attention steers the gaze unless held (by a behaviour that owns the head); a release
  /// lets it steer again after `after_s` of robot time.
  void HoldAttention();
  void ResumeAttentionAfter(double after_s);
  /// The target a request fixated is held while it is tracked; this hands it to attention
  /// (GazeLoop::ReleaseRequest), as a poke does when it ends: its target was the poke's.
  void ReleaseRequest();

  /// While held, the head stays on the references it had when the hold began, whatever the
  /// gaze controller asks: a poke's motion segmentation needs a still camera. Lock-free.
  void HoldHeadStill(bool hold) { hold_still_ = hold; }

  GazeSnapshot Snapshot() const;
  /// The latest pair the perception loop processed; none before the first (or since Reset()).
  std::optional<GazeView> LatestView() const;
  std::vector<tracking::EgomapEntry> EgomapEntries() const { return egomap_->entries(); }
  const tracking::Egomap& egomap() const { return *egomap_; }
  /// The direction from the left eye, as the head is now, to a torso-frame point: what
  /// a look at a direction turns to, to look at the point.
  tracking::GazeDirection DirectionFromEye(const Eigen::Vector3d& p_Torso) const;
  /// Removes an egomap entry (of a forgotten object); false if there is none.
  /// @throws tracking::EgomapError if the write fails.
  bool RemoveEgomapEntry(const std::string& target) { return egomap_->Remove(target); }
  /// Files a sighting of `target` made outside the loop (a find that saw it where the gaze
  /// holds a place and tracks nothing): at left-eye pixel `uv` as the head is now, as far
  /// away as the fixation point; tracking::Egomap::Record. Returns the id it is filed under.
  /// @throws tracking::EgomapError if the write fails.
  std::string FileSighting(const std::string& target, const Eigen::Vector2d& uv, const tracking::ColourHistogram& histogram);
  const GazeEvents& events() const { return events_; }
  /// What the control tick spent on the stage's locks (it only ever tries them).
  const LockWaitMeter& control_waits() const { return control_waits_; }
  /// Control ticks whose exchange with the perception half waited for a later tick.
  /// Read it from the control thread or once the robot no longer ticks.
  uint64_t control_deferred() const { return control_->deferred(); }

  /// Starts the gaze afresh from the robot's head as it is now (after a sim reset): no
  /// target, no motion, the attention and the tracker new; the egomap is kept.
  void Reset();

  /// Run-time settings; unset ones keep their value. @throws std::invalid_argument.
  void SetParams(std::optional<double> eye_s, std::optional<double> neck_s, std::optional<double> vor_gain);

 private:
  struct Pair {
    tracking::StereoFrame frame;
    int64_t stamp_ns = 0;
  };
  /// What the perception half last made of the target, for snapshots.
  struct Seen {
    std::string target;
    tracking::TrackerState tracker_state = tracking::TrackerState::kIdle;
    cv::Point2d target_px;
  };
  std::optional<Robot::HeadPositions> Control(const RobotState& state);
  /// Events of the controller's motion, for the control tick to hand over; true when a
  /// motion began or ended.
  bool ReportMotion(const tracking::GazeController& c, double time_s);
  void Perceive(Pair& pair);
  void Issue(const LookTarget& target, const Issued& issued);
  tracking::HeadState HeadAt(double time_s) const;
  tracking::HeadState Now() const;
  GazeSnapshot SnapshotOf(const tracking::ControllerStatus& status, const Seen& seen) const;
  void Notify();

  Robot& robot_;
  Options options_;
  tracking::GazeLoop::Options loop_options_;  // of every GazeLoop the stage makes
  std::unique_ptr<tracking::Egomap> egomap_;
  TypedWriter<gaze_msgs::msg::GazeStatePubSubType> state_writer_;
  FramePublisher attention_publisher_;
  GazeEvents events_;
  LockWaitMeter control_waits_;
  mutable std::mutex progress_mutex_;
  std::function<void()> on_progress_;

  tracking::GazeLink link_;  // the one place the two halves meet
  // Control tick only.
  std::unique_ptr<tracking::GazeControl> control_;
  bool moving_ = false, eyes_moving_ = false;
  std::vector<tracking::HeadState> unflushed_history_;  // ticks not yet in history_
  std::vector<GazeEvent> unflushed_events_;              // events not yet in events_
  std::optional<tracking::JointAngles> still_at_;        // the references held still
  // Worker only.
  std::unique_ptr<tracking::GazeLoop> loop_;
  bool after_reset_ = false;  ///< on the worker: until a pair of the reset world arrives
  uint64_t egomap_failures_ = 0;

  // Shared, each behind a short critical section or atomic.
  mutable std::mutex history_mutex_;
  std::deque<tracking::HeadState> history_;  // the last 2 s of control ticks
  std::mutex pair_mutex_;
  std::deque<Frame> pending_[2];  // each eye's latest frames, waiting for their pair
  mutable std::mutex seen_mutex_;
  Seen seen_;
  double eye_s_ = 0, neck_s_ = 0, vor_gain_ = 0;  // as set, before the control tick has them
  std::optional<GazeView> view_;  // the latest pair, without its heat map
  cv::Mat view_salience_;         // its attention map, drawn as a heat map only when asked for
  std::atomic<uint64_t> ticks_{0}, motions_done_{0}, searches_done_{0}, frames_{0};
  std::atomic<bool> moving_now_{false}, restart_motion_{false}, reset_control_{false};
  std::atomic<bool> attention_held_{false}, resume_attention_{false}, hold_still_{false};
  std::atomic<double> attention_resumes_s_{std::numeric_limits<double>::infinity()};
  std::unique_ptr<LatestWorker<Pair>> worker_;  // last: stopped first
};

}  // namespace gazed
