#pragma once

#include <opencv2/core/types.hpp>

#include "service/camera/camera_options.h"
#include "tracking/gaze_geometry.h"

namespace gazed {

/// The service's one pinhole model of a camera, for every stage: frames of `size` (a
/// video's own, else camera.width x camera.height) across camera.fov_deg, square pixels,
/// the principal point at the image centre (as the simulated eyes render).
tracking::Pinhole PinholeOf(const CameraOptions& camera, cv::Size size);

}  // namespace gazed
