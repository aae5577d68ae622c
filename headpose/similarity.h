#pragma once

#include <optional>
#include <vector>

#include <opencv2/core.hpp>

namespace gazed::headpose {

/// A 2D similarity p' = scale * R(theta) * p + t (image pixels, y down, so positive theta
/// turns clockwise in the image).
struct Similarity {
  double scale = 1;
  double theta = 0;  ///< radians
  cv::Point2d t{0, 0};

  cv::Point2d Apply(const cv::Point2d& p) const;
  Similarity Inverse() const;
  /// The similarity that applies `first`, then this one.
  Similarity After(const Similarity& first) const;
  /// `gain` of the way from this one to `to`: scale geometrically, the turn the short way.
  Similarity Toward(const Similarity& to, double gain) const;
};

/// Robust (RANSAC, then least squares on the inliers) similarity taking `from` to `to`;
/// nullopt with fewer than 3 points or no consensus. `inliers`, if given, gets one flag
/// per point.
std::optional<Similarity> FitSimilarity(const std::vector<cv::Point2f>& from, const std::vector<cv::Point2f>& to,
                                        double inlier_px, std::vector<unsigned char>* inliers = nullptr);

}  // namespace gazed::headpose
