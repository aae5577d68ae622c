#pragma once

#include <string>

#include <opencv2/core/mat.hpp>

namespace gazed::segmentation {

/// Weight of an allegiance the cut must keep: the thesis' "infinite" cost (3.5).
inline constexpr float kCertain = 1e4f;

struct MinCutOptions {
  /// Cost of cutting an edge at a pixel with evidence, as a multiple of the pixels'
  /// distance (thesis 3.5: "double the cost", so isolated evidence is not cut around at
  /// almost no cost), >= 1.
  double assigned_factor = 2.0;
  /// The image border is background (thesis figure 3-7's examples).
  bool border_is_background = true;

  /// True if every field is in range; else false naming each offending field.
  bool IsValid(std::string* error) const;
};

/// Figure/ground by a minimum cut (thesis 3.5, figures 3-5 and 3-6): a node per pixel, the
/// foreground and background nodes, and an edge between each pixel and its 16 neighbours
/// (8-connected plus knight moves, so a cut's cost is within 2% of its Euclidean
/// perimeter) costing their distance D, or assigned_factor * D if either has evidence.
/// `foreground` and `background` (CV_32FC1, >= 0, the same size) are each pixel's
/// allegiances: the cost of labelling it the other way (kCertain to force it; 0: no
/// evidence). Max-flow is Boykov-Kolmogorov's (cv::detail::GCGraph).
/// Returns CV_8UC1: 255 for the figure, 0 for the ground.
/// @throws std::invalid_argument for mismatched, empty, non-float or negative inputs.
cv::Mat MinCutFigureGround(const cv::Mat& foreground, const cv::Mat& background, const MinCutOptions& options = {});

}  // namespace gazed::segmentation
