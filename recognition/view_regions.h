#pragma once

#include <opencv2/core/mat.hpp>

#include "recognition/orientation_filter.h"
#include "recognition/oriented_regions.h"

namespace gazed::recognition {

/// The oriented regions of a colour image as recognition sees it: its grey levels through
/// the memory-based orientation filter, then region growing.
/// @throws std::invalid_argument for an image that is not CV_8UC3 (RGB) or is under 4x4.
OrientedRegions RegionsOf(const cv::Mat& rgb, const OrientationFilter& filter, const OrientedRegionOptions& options = {});

}  // namespace gazed::recognition
