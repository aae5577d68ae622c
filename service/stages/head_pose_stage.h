#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>

#include "gaze_msgs/msg/HeadPosePubSubTypes.h"
#include "headpose/fused/head_pose_trackers.h"
#include "service/base/frame.h"
#include "service/base/latest_worker.h"
#include "service/base/mailbox.h"
#include "service/base/status_board.h"
#include "service/dds/dds_endpoint.h"
#include "tracking/gaze_geometry.h"

namespace gazed {

/// The head pose tracker's estimate for one frame of a camera.
struct HeadPoseSample {
  uint64_t count = 0;  ///< 1 for the stage's first frame, then 2, 3...
  int64_t stamp_ns = 0;
  uint64_t frame_sequence = 0;
  headpose::HeadPoseEstimate estimate;
};

/// Runs a head pose tracker (by default flat-track, thesis 8.7) on the frames of one camera,
/// on the stage's own worker (a frame it has no time for gives way to the next), and
/// publishes each estimate as gaze_msgs/HeadPose on rt/gazed/<camera>/head_pose. Frames
/// that carry the camera's pose (the robot's eyes) tell the tracker how far the eye turned
/// since the frame tracked before. gRPC handlers read the latest estimate or wait for the
/// next one from any thread.
class HeadPoseStage {
 public:
  /// `tracker` one of headpose::HeadPoseTrackerNames(), `camera_model` the camera's frames'.
  /// @throws std::invalid_argument for another tracker; std::runtime_error if the DDS
  /// writer cannot be made or the tracker cannot start (e.g. a model file is missing).
  HeadPoseStage(DdsParticipant& dds, std::string camera, const std::string& tracker,
                const tracking::Pinhole& camera_model);

  /// The frame-loop sink: hands the frame to the worker, which tracks, publishes and wakes
  /// waiting readers. Returns at once.
  void OnFrame(const Frame& frame) { worker_.Post(frame); }

  const std::string& camera() const { return camera_; }
  std::optional<HeadPoseSample> Latest() const;
  /// The first sample with count > `after`, waiting until `deadline` at most.
  std::optional<HeadPoseSample> WaitNewer(uint64_t after, std::chrono::steady_clock::time_point deadline) const;

 private:
  void Track(const Frame& frame);

  std::string camera_;
  std::string frame_id_;
  tracking::Pinhole camera_model_;
  headpose::HeadPoseTracker tracker_;  // worker only
  std::optional<Eigen::Isometry3d> last_X_WorldCamera_;  // worker only: of the last frame tracked
  TypedWriter<gaze_msgs::msg::HeadPosePubSubType> writer_;
  Mailbox<HeadPoseSample> latest_;
  LatestWorker<Frame> worker_;  // last: stopped first
};

}  // namespace gazed
