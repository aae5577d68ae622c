#pragma once

#include <array>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "recognition/orientation_filter.h"

namespace gazed::recognition {

/// What a segmented view of an object is like, to compare views by (thesis 5.10): its
/// colours, the orientations inside it, and its silhouette's shape.
struct ViewSignature {
  cv::Mat colour;                  ///< CV_32FC1 hue x saturation histogram of the masked pixels, summing to 1
  std::vector<float> orientation;  ///< kOrientationBins of [0, pi), strength-weighted, summing to 1
  std::array<double, 4> hu{};      ///< the first four Hu moments of the mask, as -sign(h) log10 |h|
};

constexpr int kOrientationBins = 36;

/// The hue x saturation histogram of `rgb`'s pixels on `mask`, summing to 1 (CV_32FC1).
/// @throws std::invalid_argument for a view that is not CV_8UC3 with a CV_8UC1 mask of its
/// size, or an empty mask.
cv::Mat ColourHistogram(const cv::Mat& rgb, const cv::Mat& mask);

/// @throws std::invalid_argument as ColourHistogram.
ViewSignature SignatureOf(const cv::Mat& rgb, const cv::Mat& mask, const OrientationFilter& filter);

/// Histogram intersection of the colours (Swain and Ballard), [0, 1].
double ColourSimilarity(const cv::Mat& a, const cv::Mat& b);
double ColourSimilarity(const ViewSignature& a, const ViewSignature& b);
/// Histogram intersection of the orientations at the best circular shift (the object
/// may have turned), [0, 1].
double OrientationSimilarity(const ViewSignature& a, const ViewSignature& b);
/// Euclidean distance between the log Hu moments, >= 0.
double ShapeDistance(const ViewSignature& a, const ViewSignature& b);

}  // namespace gazed::recognition
