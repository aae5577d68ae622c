#pragma once

#include <opencv2/core.hpp>

namespace gazed::headpose {

/// How the camera's own turn moved the image from one frame to the next: the homography
/// that takes a pixel of the previous frame to where the same far-away point lies in this
/// one (for a pinhole camera K turned by R: K R K^-1, tracking::EgoMotion). An active
/// camera (the robot's eyes) turns between frames; a tracker that takes the image still
/// would read the turn as the head moving.
using CameraMotion = cv::Matx33d;

/// A still camera's: the identity.
inline CameraMotion StillCamera() { return CameraMotion::eye(); }

/// True if `motion` moves no pixel of an image of `size` by more than `tolerance_px`.
bool IsStill(const CameraMotion& motion, const cv::Size& size, double tolerance_px = 0.05);

/// `p` carried by `motion`.
cv::Point2f Moved(const CameraMotion& motion, const cv::Point2f& p);

/// The previous frame `before` laid over the current frame's pixels by `motion`; where the
/// previous frame saw nothing (what the turn brought into view) it holds `now`'s pixels,
/// so differencing finds no change there. `now` must have `before`'s size and type.
cv::Mat WarpOnto(const cv::Mat& before, const cv::Mat& now, const CameraMotion& motion);

/// A mask carried by `motion` (nearest neighbour); what comes into view is 0.
cv::Mat WarpMask(const cv::Mat& mask, const CameraMotion& motion);

}  // namespace gazed::headpose
