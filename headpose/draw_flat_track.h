#pragma once

#include <opencv2/core.hpp>

#include "headpose/flat_track.h"

namespace gazed::headpose {

/// Draws the tracker's state over `rgb` (CV_8UC3, the frame it was computed on): head
/// outline (green) and its probe hits, the mesh (nodes with surface coordinates coloured
/// by the sign of s_x as in figure 8-19, others grey), the parallel region (yellow), the
/// eyes (cyan; magenta on a frontal detection), and the head's axes (x red, y green,
/// face direction blue) with yaw/pitch/roll.
void DrawFlatTrack(cv::Mat& rgb, const FlatTrackState& state);

}  // namespace gazed::headpose
