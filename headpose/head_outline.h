#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace gazed::headpose {

/// Tuning of the head outline search (thesis 8.7.1, figure 8-14).
struct HeadOutlineOptions {
  int num_probes = 36;           ///< probes radiated evenly in all directions, >= 5 (an ellipse needs 5 points)
  double max_probe_px = 120;     ///< a probe that has not left the body by then is dropped, > 0
  double wander_ratio = 1.5;     ///< probes longer than this times the median wander into the body, >= 1
  double max_fit_error = 0.12;   ///< rms relative radial misfit of a good ellipse, > 0
  double min_semi_axis_px = 12;  ///< smaller ellipses are not heads, > 0
  double max_tilt_deg = 50;      ///< ellipses tilted further from upright are not heads, [0, 90]
  /// A head is at most this much taller than wide (hair included); a taller fit has run
  /// down onto the neck or a skin-coloured body, and is cut back from the bottom. >= 1.
  double max_aspect = 1.6;

  /// True if every field is in range; else false naming each offending field, its value
  /// and its range in `error` (if not null).
  bool IsValid(std::string* error) const;
};

/// An oriented ellipse fit to the contour points that radial probes met.
struct HeadOutline {
  bool valid = false;
  /// Upright form: size.height >= size.width (height along the head's vertical axis),
  /// angle in degrees, clockwise in the image, the head's tilt from upright.
  cv::RotatedRect ellipse;
  double fit_error = 1;  ///< rms of |r_hit / r_ellipse - 1| over the kept probes
  cv::Point2f probe_origin;
  std::vector<cv::Point2f> hits;  ///< where each kept probe left the body
};

/// Finds the head on a body mask (CV_8UC1, non-zero = body): probes start near the top
/// of the body, those that wander back down the body are dropped, an ellipse is fit to
/// the rest, then probing is repeated once from the ellipse centre.
HeadOutline FindHeadOutline(const cv::Mat& body_mask, const HeadOutlineOptions& options);

/// Refines a predicted outline on `mask`: probes from its centre; hits further than
/// `max_deviation` (relative) from the prediction are treated as wandering.
HeadOutline RefineHeadOutline(const cv::Mat& mask, const cv::RotatedRect& predicted, double max_deviation,
                              const HeadOutlineOptions& options);

/// The same ellipse with height >= width and the angle nearest `reference_deg`.
cv::RotatedRect UprightEllipse(const cv::RotatedRect& e, double reference_deg = 0);

/// `e` (upright form) at most `max_aspect` times taller than wide, its top kept.
cv::RotatedRect HeadShaped(const cv::RotatedRect& e, double max_aspect);

/// Relative radial distance of `p` from the ellipse: 0 at the centre, 1 on the outline.
double EllipseRadius(const cv::RotatedRect& e, const cv::Point2f& p);

}  // namespace gazed::headpose
