#pragma once

#include <array>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace gazed::segmentation {

/// Hue and saturation bins of RegionFeatures::histogram.
inline constexpr int kHueBins = 8, kSaturationBins = 4;

/// What a segmented region looks like, for recognition and for figure 3-13.
struct RegionFeatures {
  int area_px = 0;
  cv::Rect box;
  cv::Point2d centroid;
  std::array<double, 7> hu{};  ///< Hu's moment invariants; hu[1] is the thesis' Phi_2 (anisotropy)
  /// Hue x saturation of the region's pixels, kHueBins * kSaturationBins, row-major by hue,
  /// summing to 1 (all zero for an empty region).
  std::array<float, kHueBins * kSaturationBins> histogram{};
};

/// Intersection over union of two masks (CV_8UC1, non-zero inside, one size); 0 if both
/// are empty. For scoring a segmentation against the truth.
double MaskIoU(const cv::Mat& a, const cv::Mat& b);

/// The features of `mask` (CV_8UC1, non-zero inside) on `rgb` (CV_8UC3, the same size).
/// @throws std::invalid_argument for mismatched or mistyped inputs.
RegionFeatures DescribeRegion(const cv::Mat& mask, const cv::Mat& rgb);

}  // namespace gazed::segmentation
