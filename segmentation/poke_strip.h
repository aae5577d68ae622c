#pragma once

#include <opencv2/core/mat.hpp>

namespace gazed::segmentation {

/// Figure 3-11 as one RGB image: the contact frame, the motion evidence (white where the
/// object moved, red where the arm did) and the contact frame with all but the mask
/// dimmed. `contact_rgb` CV_8UC3; the rest CV_8UC1 of its size, non-zero inside (the mask
/// may be empty: nothing is kept bright then).
cv::Mat DrawPokeStrip(const cv::Mat& contact_rgb, const cv::Mat& object_evidence, const cv::Mat& arm_evidence,
                      const cv::Mat& mask);

}  // namespace gazed::segmentation
