#pragma once

#include <opencv2/core.hpp>

namespace gazed::headpose {

/// A hue/saturation histogram of the face's own colour (thesis 8.7.1). It is taken from
/// the inside of a good head ellipse only, shrunk by `inner_fraction`, erring on the side
/// of caution: hair and background near the rim stay out of it. Beside it, the same colours
/// weighed against those of a ring around the head: there every colour the face shows more
/// of than its surroundings is skin, shadowed or flushed, and where the surroundings
/// begin it is not.
class SkinModel {
 public:
  /// Builds the histograms from `rgb` (CV_8UC3) inside `outline` scaled by
  /// `inner_fraction` in (0, 1], and in a ring round `outline`.
  void Initialise(const cv::Mat& rgb, const cv::RotatedRect& outline, double inner_fraction);
  void Reset();
  bool initialised() const { return !hist_.empty(); }

  /// Per-pixel likelihood of skin, CV_8UC1, 255 = the most common face colour; all
  /// zero before Initialise().
  cv::Mat Likelihood(const cv::Mat& rgb) const;
  /// Per-pixel probability that a colour is the face's rather than its surroundings'
  /// (even priors), CV_8UC1, scaled as Likelihood(); all zero before Initialise().
  cv::Mat AgainstSurroundings(const cv::Mat& rgb) const;

 private:
  cv::Mat hist_;
  cv::Mat against_surroundings_;
};

}  // namespace gazed::headpose
