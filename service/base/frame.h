#pragma once

#include <cstdint>
#include <optional>

#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>

namespace gazed {

/// One camera image as it enters the frame loop.
struct Frame {
  cv::Mat rgb;             ///< CV_8UC3, RGB channel order, owns its pixels
  int64_t stamp_ns = 0;    ///< capture time, ns since the Unix epoch of the source's clock
  uint64_t sequence = 0;   ///< 0, 1, 2... per source; a gap means the source skipped frames
  /// Pose of the camera's optical frame in the world when the frame was taken, if the
  /// source knows it (the robot's eyes do).
  std::optional<Eigen::Isometry3d> X_WorldCamera;
};

}  // namespace gazed
