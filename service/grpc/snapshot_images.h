#pragma once

#include <string>

#include <opencv2/core/mat.hpp>

#include "service/base/png.h"
#include "service/stages/gaze_stage.h"
#include "service/stages/recognition_stage.h"

namespace gazed {

/// The left eye of `view` with the tracker's target marked: a box and a cross at its pixel
/// labelled with its id and state while tracking or slipping, only the label once it is
/// lost, "no target" without one. RGB, a new image.
cv::Mat MarkTarget(const GazeView& view);

/// `rgb` with each of `result`'s sightings boxed and labelled with its object's id and
/// confidence, "no known object" without any. RGB, a new image.
cv::Mat MarkSightings(const cv::Mat& rgb, const RecognitionResult& result);


}  // namespace gazed
