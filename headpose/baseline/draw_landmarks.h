#pragma once

#include <opencv2/core.hpp>

#include "headpose/baseline/landmark_baseline.h"

namespace gazed::headpose {

/// Draws the face box and the 68 landmarks of `pose` on `rgb` (CV_8UC3); the points the
/// pose is fitted to are drawn larger. Draws nothing when no landmarks were found.
void DrawLandmarks(cv::Mat& rgb, const LandmarkPose& pose);

}  // namespace gazed::headpose
