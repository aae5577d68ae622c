#pragma once

#include <array>
#include <vector>

#include "headpose/head_pose.h"

namespace gazed::flattrack_eval {

/// How closely two trackers agree on a video with no ground truth: both are re-based to
/// their poses at the first frame where both have one (as the BU protocol re-bases to frame
/// 0), then compared over the frames where both have a pose of their own.
struct PoseAgreement {
  int both = 0;                       ///< frames where both trackers have a pose
  std::array<double, 3> mean_abs{};   ///< mean |a - b| over those, deg: yaw, pitch, roll
  int within = 0;                     ///< of those, frames inside `floor` on every axis
  std::vector<headpose::EulerDeg> a, b;  ///< re-based; meaningful where the tracker has a pose
  double MeanAbs() const { return (mean_abs[0] + mean_abs[1] + mean_abs[2]) / 3; }
};

/// The thesis' floor for a head tracker: yaw and roll within about 5 deg, pitch within 10.
inline constexpr headpose::EulerDeg kThesisFloorDeg{5, 10, 5};

/// Compares `a` with `b` frame by frame (`*_valid`: the tracker has a pose of its own at
/// that frame). All four vectors the same length, else std::invalid_argument.
PoseAgreement ComparePoses(const std::vector<headpose::EulerDeg>& a, const std::vector<bool>& a_valid,
                           const std::vector<headpose::EulerDeg>& b, const std::vector<bool>& b_valid,
                           const headpose::EulerDeg& floor = kThesisFloorDeg);

}  // namespace gazed::flattrack_eval
