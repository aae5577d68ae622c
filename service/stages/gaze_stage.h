#pragma once

#include <chrono>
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

#include "service/dds/dds_endpoint.h"
#include "service/camera/frame.h"
#include "gaze_msgs/msg/GazeStatePubSubTypes.h"
#include "service/dds/publishers.h"
#include "service/robot/robot.h"
#include "tracking/egomap.h"
#include "tracking/gaze_loop.h"

namespace gazed {

/// A request to LookAt that cannot be carried out as asked; `code` says why.
class GazeRequestError : public std::runtime_error {
 public:
  enum class Code { kInvalid, kUnreachable, kUnknownTarget, kNotReady, kDeadline };
  GazeRequestError(Code code, const std::string& message) : std::runtime_error(message), code_(code) {}
  Code code() const { return code_; }

 private:
  Code code_;
};

/// Something the gaze did, for the event stream.
struct GazeEvent {
  uint64_t count = 0;  ///< 1, 2, 3... in order
  double time_s = 0;   ///< robot clock
  std::string kind;    ///< motion_onset, motion_done, saccade_onset, saccade_done, target_lost, ...
  std::string detail;
};

/// The gaze now: joints, controller and tracker.
struct GazeSnapshot {
  double time_s = 0;
  tracking::JointAngles q{};
  tracking::GazeMode mode = tracking::GazeMode::kHold;
  bool eyes_done = true, neck_done = true;
  Eigen::Vector3d fixation_Torso = Eigen::Vector3d::Zero();
  tracking::GazeDirection gaze;  ///< the left eye's optical axis
  std::string target;
  tracking::TrackerState tracker_state = tracking::TrackerState::kIdle;
  cv::Point2d target_px;
  double eye_trajectory_s = 0, neck_trajectory_s = 0, vor_gain = 0;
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

/// The gaze of thesis figure 8-1 in the service: the perception loop (attention, tracker,
/// egomap) on both eyes' frames, the gaze controller on the robot's control loop, and the
/// requests that steer it. Publishes the gaze state (rt/gazed/gaze_state) and the
/// attention map (rt/gazed/attention/image_raw, a heat map of the left eye) per frame.
/// Thread-safe: frames, control ticks and requests come from different threads.
class GazeStage {
 public:
  struct Options {
    tracking::Pinhole camera;
    std::string egomap_path;
  };

  /// Installs the head controller on `robot` (removed again on destruction); both must
  /// outlive the stage. @throws tracking::EgomapError for an unusable egomap file and
  /// std::runtime_error if a DDS writer or the face cascade cannot be made.
  GazeStage(Robot& robot, DdsParticipant& dds, const Options& options);
  ~GazeStage();

  /// Frame-loop sink of one eye: a pair with the same stamp goes to the perception loop,
  /// which runs on the stage's own thread (a pair it has no time for gives way to the next).
  void OnEyeFrame(sim::Eye eye, const Frame& frame);

  /// Turns the gaze to `target` and waits until the eyes are on it and the neck has
  /// settled, or `deadline`. @throws GazeRequestError.
  GazeSnapshot LookAt(const LookTarget& target, std::chrono::steady_clock::time_point deadline);

  GazeSnapshot Snapshot() const;
  /// The latest pair the perception loop processed; none before the first (or since Reset()).
  std::optional<GazeView> LatestView() const;
  std::vector<tracking::EgomapEntry> EgomapEntries() const;
  const tracking::Egomap& egomap() const { return *egomap_; }
  /// The first event with count > `after`, waiting until `deadline` at most.
  std::optional<GazeEvent> WaitEvent(uint64_t after, std::chrono::steady_clock::time_point deadline) const;
  uint64_t event_count() const;

  /// Starts the gaze afresh from the robot's head as it is now (after a sim reset): no
  /// target, no motion, the attention and the tracker new; the egomap is kept.
  void Reset();

  /// Run-time settings; unset ones keep their value. @throws std::invalid_argument.
  void SetParams(std::optional<double> eye_s, std::optional<double> neck_s, std::optional<double> vor_gain);

 private:
  std::optional<Robot::HeadPositions> Control(const RobotState& state);
  void RunLoop(const tracking::StereoFrame& frame, int64_t stamp_ns);
  void AddEvent(double time_s, std::string kind, std::string detail = "");
  tracking::HeadState HeadAt(double time_s) const;
  GazeSnapshot SnapshotLocked() const;

  Robot& robot_;
  Options options_;
  std::unique_ptr<tracking::Egomap> egomap_;
  std::unique_ptr<tracking::GazeLoop> loop_;
  TypedWriter<gaze_msgs::msg::GazeStatePubSubType> state_writer_;
  FramePublisher attention_publisher_;

  mutable std::mutex mutex_;
  mutable std::condition_variable_any changed_;
  tracking::HeadState now_;
  std::deque<tracking::HeadState> history_;  // the last 2 s of control ticks
  std::deque<Frame> pending_[2];             // each eye's latest frames, waiting for their pair
  std::optional<std::pair<tracking::StereoFrame, int64_t>> next_pair_;  // for the worker, with its stamp
  std::deque<GazeEvent> events_;
  std::optional<GazeView> view_;  // the latest pair, for LatestView(), without its heat map
  cv::Mat view_salience_;         // its attention map, drawn as a heat map only when asked for
  uint64_t event_count_ = 0;
  bool moving_ = false, eyes_moving_ = false;
  uint64_t motions_done_ = 0, ticks_ = 0, frames_ = 0;
  uint64_t searches_done_ = 0;  // looks for an egomap entry or the person that found it or not
  uint64_t egomap_failures_ = 0;
  double attention_resumes_s_ = std::numeric_limits<double>::infinity();  // a request holds attention off until this robot time
  std::jthread worker_;  // last: stopped first
};

}  // namespace gazed
