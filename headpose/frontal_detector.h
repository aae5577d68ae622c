#pragma once

#include <string>

#include <opencv2/core.hpp>
#include <opencv2/objdetect.hpp>

#include "eye_paths.h"

namespace gazed::headpose {

/// Tuning of the frontal pose detector (thesis 8.7.1).
struct FrontalParams {
  double min_symmetry = 0.4;       ///< normalised correlation of the face with its mirror image
  double max_bridge_offset = 0.03; ///< |bridge x - outline axis| / face width (~0.005 per degree of yaw)
  double max_eye_tilt_deg = 20;
  /// Viola-Jones cascade that must also fire on the upright face patch; empty = none.
  std::string cascade_path;
};

struct FrontalResult {
  bool frontal = false;
  double symmetry = 0;       ///< in [-1, 1]
  double bridge_offset = 1;  ///< fraction of the face width
  bool cascade_hit = false;  ///< true when there is no cascade
};

/// Decides whether an upright face patch (the head outline warped so its axis is the
/// patch's vertical centre line) shows a frontal face: eyes found, the nose bridge (the
/// midpoint of the eyes) on the outline's axis, and the face close to mirror symmetric
/// about the eye-bridge axis. Not thread-safe (the cascade keeps scratch state).
class FrontalDetector {
 public:
  /// @throws std::invalid_argument if a cascade path is given and does not load.
  explicit FrontalDetector(const FrontalParams& params);

  /// `face` is CV_8UC1; `eyes` are in its pixel coordinates.
  FrontalResult Detect(const cv::Mat& face, const EyePair& eyes);

 private:
  FrontalParams params_;
  cv::CascadeClassifier cascade_;
};

/// Mirror symmetry of `face` about the vertical line through `axis_x` that is
/// perpendicular to the eye line: rows from `top` to `bottom`, half-width `half`.
double MirrorSymmetry(const cv::Mat& face, const EyePair& eyes, int top, int bottom, int half);

}  // namespace gazed::headpose
