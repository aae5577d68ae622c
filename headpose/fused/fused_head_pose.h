#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "headpose/baseline/landmark_baseline.h"
#include "headpose/flat_track.h"

namespace gazed::headpose {

struct FusedHeadPoseOptions {
  FlatTrackOptions flat_track;
  LandmarkBaselineOptions landmarks;
  /// Landmark fits at or above this confidence correct the pose, [0, 1].
  double min_landmark_confidence = 0.3;
  /// Share of the way to a confident landmark pose the fused pose goes each frame, (0, 1]:
  /// the landmarks' noise averaged over about 1/gain frames, flat-track's offsets undone
  /// as fast.
  double landmark_gain = 0.2;
  /// Frames the pose is still reported, at falling confidence, with neither tracker
  /// carrying it; then it is dropped. >= 0.
  int hold_frames = 10;

  /// True if every field is in range; else false naming each offending field.
  bool IsValid(std::string* error) const;
};

struct FusedPose {
  bool found = false;
  EulerDeg euler;
  double confidence = 0;  ///< [0, 1]
  bool corrected = false;  ///< a confident landmark fit pulled the pose this frame
  bool carried = false;    ///< flat-track's rotation since the last frame moved it
  bool anchored = false;   ///< the pose was taken afresh this frame (first, or after a drop)
};

/// Head pose from both trackers in one filter, beyond the thesis: flat-track's rotation
/// from frame to frame moves the pose (smooth, and it holds through large yaw, blur and
/// occlusion), and each confident landmark fit pulls it part of the way to the landmarks'
/// absolute pose (which does not drift and starts right). The first pose is the landmarks'
/// when they have one, else flat-track's. One face, one camera, not thread-safe.
class FusedHeadPose {
 public:
  /// @throws std::invalid_argument if !options.IsValid(); what either tracker throws.
  explicit FusedHeadPose(const FusedHeadPoseOptions& options);

  /// `rgb` CV_8UC3; std::invalid_argument otherwise. `camera`: the camera's own turn since
  /// the last frame, passed to both trackers (camera_motion.h).
  FusedPose Track(const cv::Mat& rgb, const CameraMotion& camera = StillCamera());
  void Reset();

  const FlatTrack& flat_track() const { return flat_track_; }
  const LandmarkPose& landmarks() const { return landmark_; }

 private:
  FusedHeadPoseOptions options_;
  FlatTrack flat_track_;
  LandmarkBaseline landmarks_;
  LandmarkPose landmark_;
  std::optional<Eigen::Matrix3d> pose_;        // R_camera_head
  std::optional<Eigen::Matrix3d> last_flat_;   // flat-track's last oriented rotation
  double last_confidence_ = 0;
  int unsupported_ = 0;                        // frames neither tracker carried the pose
};

}  // namespace gazed::headpose
