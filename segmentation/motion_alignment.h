#pragma once

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace gazed::segmentation {

/// The translation, pixels, that best lays the motion `from` over the motion `to` (both
/// CV_8UC1, non-zero moving, the same size): the most moving pixels in common, within
/// +-max_shift in x and y; ties go to the shorter shift. Rotation is neglected over the
/// few frames this spans (thesis 3.6, 6.4). Coarse at half resolution, then refined.
/// @throws std::invalid_argument for mismatched or non-CV_8UC1 maps or max_shift < 0.
cv::Point BestTranslation(const cv::Mat& from, const cv::Mat& to, int max_shift);

/// `m` moved by `shift`: what leaves the image is dropped, what enters is zero.
cv::Mat Translated(const cv::Mat& m, cv::Point shift);

}  // namespace gazed::segmentation
