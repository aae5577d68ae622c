#pragma once

#include <string>

#include <opencv2/core/mat.hpp>

namespace gazed::segmentation {

struct ColourRefinementOptions {
  /// GrabCut iterations, [0, 10]; 0: the figure is left as the motion cut it.
  int iterations = 2;
  /// The figure may grow this far into the ground, px, [1, 32].
  int margin_px = 6;
  /// Pixels this far inside the figure stay figure whatever their colour, px, [0, 16].
  int core_px = 3;

  /// True if every field is in range; else false naming each offending field.
  bool IsValid(std::string* error) const;
};

/// Moves the edge of a figure found from motion to where the colours of `rgb` change
/// (OpenCV's GrabCut, seeded with the figure instead of a box). Motion spreads either side
/// of an edge and misses faces that barely change, so the motion cut's edge is a few
/// pixels off; the colours of the frame place it. `figure` (CV_8UC1, 255 on the figure) is
/// probably figure, its core certainly; a band margin_px wide round it is probably ground;
/// further out, and wherever `ground` (CV_8UC1, may be empty) is set, is ground.
/// Returns CV_8UC1, 255 on the refined figure; `figure` itself if it is empty.
/// @throws std::invalid_argument for mismatched sizes or types or invalid options.
cv::Mat RefineByColour(const cv::Mat& figure, const cv::Mat& rgb, const cv::Mat& ground,
                       const ColourRefinementOptions& options = {});

}  // namespace gazed::segmentation
