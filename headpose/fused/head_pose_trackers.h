#pragma once

#include <functional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "headpose/flat_track.h"

namespace gazed::headpose {

/// What a tracker makes of a frame: its estimate, and the points it follows to make it.
struct TrackedHead {
  HeadPoseEstimate estimate;
  std::vector<TrackedPoint> points;
};

/// A head pose tracker as one call per frame (CV_8UC3 RGB in, and the camera's own turn
/// since the last frame: StillCamera() for a camera that does not move), its estimate in
/// flat-track's terms: "tracked" a head is followed, "oriented" the angles are meaningful.
using HeadPoseTracker = std::function<TrackedHead(const cv::Mat& rgb, const CameraMotion& camera)>;

/// The names a client can choose from: flat-track, landmarks, fused.
const std::vector<std::string>& HeadPoseTrackerNames();

/// A new tracker of that name for frames of focal length `focal_px`. The landmark
/// baseline has no flat-track coordinates, and its position is the generic face's nose tip
/// in head half-widths (the face is average-sized). @throws std::invalid_argument naming
/// the choices for another name; what the tracker's constructor throws.
HeadPoseTracker MakeHeadPoseTracker(const std::string& name, double focal_px);

}  // namespace gazed::headpose
