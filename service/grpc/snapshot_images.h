#pragma once

#include <string>

#include <opencv2/core/mat.hpp>

#include "service/stages/gaze_stage.h"

namespace gazed {

/// The left eye of `view` with the tracker's target marked: a box and a cross at its pixel
/// labelled with its id and state while tracking or slipping, only the label once it is
/// lost, "no target" without one. RGB, a new image.
cv::Mat MarkTarget(const GazeView& view);

/// `rgb` (CV_8UC3, RGB) as the bytes of a PNG file. @throws std::runtime_error if OpenCV
/// cannot encode it.
std::string EncodePng(const cv::Mat& rgb);

}  // namespace gazed
