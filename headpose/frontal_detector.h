#pragma once

#include <optional>
#include <string>

#include <opencv2/core.hpp>

#include "headpose/eye_paths.h"
#include "headpose/face_cascade.h"

namespace gazed::headpose {

/// Tuning of the frontal pose detector (thesis 8.7.1).
struct FrontalOptions {
  /// Normalised correlation (in [-1, 1]) of the face with its mirror image that a frontal
  /// face reaches; any finite number (above 1 no face is frontal).
  double min_symmetry = 0.4;
  double max_bridge_offset = 0.05; ///< |bridge x - outline axis| / face width (~0.005 per degree of yaw), >= 0
  double max_eye_tilt_deg = 20;    ///< of the line through the eyes, [0, 90]
  /// |face box centre x - outline axis| / face width: the box follows the features as the
  /// head turns, the outline does not. >= 0.
  double max_box_offset = 0.04;
  /// Viola-Jones cascade that must also fire on the upright face patch; empty = none (the
  /// detector's constructor finds out whether it loads).
  std::string cascade_path;

  /// True if every field is in range; else false naming each offending field, its value
  /// and its range in `error` (if not null).
  bool IsValid(std::string* error) const;
};

struct FrontalResult {
  bool frontal = false;
  double symmetry = 0;       ///< in [-1, 1]
  double bridge_offset = 1;  ///< fraction of the face width
  bool cascade_hit = false;  ///< true when there is no cascade
  double box_offset = 0;     ///< fraction of the face width; 0 without a box
};

/// Decides whether an upright face patch (the head outline warped so its axis is the
/// patch's vertical centre line) shows a frontal face: eyes found, the nose bridge (the
/// midpoint of the eyes) on the outline's axis, and the face close to mirror symmetric
/// about the eye-bridge axis. Not thread-safe (the cascade keeps scratch state).
class FrontalDetector {
 public:
  /// @throws std::invalid_argument if !options.IsValid() or a cascade path is given and
  /// does not load.
  explicit FrontalDetector(const FrontalOptions& options);

  /// The cascade's face on the upright face patch (CV_8UC1), nearest its centre, in the
  /// coordinates of the patch without its `margin` (px each side, context so that a face
  /// larger than the outline is still found); nullopt without a cascade.
  std::optional<cv::Rect> FindFace(const cv::Mat& face, int margin = 0);
  /// `face` is CV_8UC1; `eyes` and `face_box` (FindFace's) are in its pixel coordinates.
  /// With a cascade, a frontal face needs its box, centred on the outline's axis, with
  /// both eyes inside.
  FrontalResult Detect(const cv::Mat& face, const EyePair& eyes, const std::optional<cv::Rect>& face_box = std::nullopt);
  /// The full-frame search for a face to seed the head outline (a head that has not moved).
  std::optional<cv::Rect> FindFaceInImage(const cv::Mat& gray, int min_side) {
    return cascade_.Find(gray, min_side, {gray.cols / 2.f, gray.rows / 2.f});
  }

 private:
  FrontalOptions options_;
  FaceCascade cascade_;
};

/// The band of a face patch the eyes are searched in: inside the cascade's box when
/// there is one, else the upper middle of the patch.
cv::Rect EyeBand(const cv::Size& patch, const std::optional<cv::Rect>& face_box);

/// Where the eyes of a frontal face sit in the cascade's box (measured on the rendered
/// heads where the eye paths find them): the support when the paths find none, as on a
/// face behind glasses, whose rims every path must cross.
EyePair EyesFromFaceBox(const cv::Rect& box);

/// Mirror symmetry of `face` about the vertical line through `axis_x` that is
/// perpendicular to the eye line: rows from `top` to `bottom`, half-width `half`.
double MirrorSymmetry(const cv::Mat& face, const EyePair& eyes, int top, int bottom, int half);

}  // namespace gazed::headpose
