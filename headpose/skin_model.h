#pragma once

#include <opencv2/core.hpp>

namespace gazed::headpose {

/// A hue/saturation histogram of the face's own colour (thesis 8.7.1). It is taken from
/// the inside of a good head ellipse only, shrunk by `inner_fraction`, erring on the side
/// of caution: hair and background near the rim stay out of it.
class SkinModel {
 public:
  /// Builds the histogram from `rgb` (CV_8UC3) inside `outline` scaled by
  /// `inner_fraction` in (0, 1].
  void Initialise(const cv::Mat& rgb, const cv::RotatedRect& outline, double inner_fraction);
  void Reset() { hist_.release(); }
  bool initialised() const { return !hist_.empty(); }

  /// Per-pixel likelihood of skin, CV_8UC1, 255 = the most common face colour; all
  /// zero before Initialise().
  cv::Mat Likelihood(const cv::Mat& rgb) const;

 private:
  cv::Mat hist_;
};

}  // namespace gazed::headpose
