#include "recognition/boundary_samples.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "common/option_checks.h"

namespace gazed::recognition {
bool BoundarySamplingOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.InRange("tangent_span", tangent_span, 1, 16);
  check.InRange("side_px", side_px, 0, 4);
  check.InRange("min_contrast", min_contrast, 0, 255);
  return check.Done(error);
}

std::vector<BoundarySample> SampleBoundary(const cv::Mat& grey, const cv::Mat& mask, const BoundarySamplingOptions& options) {
  if (std::string why; !options.IsValid(&why)) throw std::invalid_argument("BoundarySamplingOptions: " + why);
  if (grey.type() != CV_8UC1 || mask.type() != CV_8UC1 || grey.size() != mask.size()) {
    throw std::invalid_argument("SampleBoundary: grey and mask must be CV_8UC1 images of one size");
  }
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  const cv::Rect inside(0, 0, grey.cols - kPatchSide + 1, grey.rows - kPatchSide + 1);
  std::vector<BoundarySample> samples;
  for (const std::vector<cv::Point>& contour : contours) {
    const int n = static_cast<int>(contour.size());
    if (n < 2 * options.tangent_span + 1) continue;  // a speck: no direction to speak of
    for (int i = 0; i < n; ++i) {
      const cv::Point2d d = cv::Point2d(contour[(i + options.tangent_span) % n] - contour[(i - options.tangent_span + n) % n]);
      const double length = std::hypot(d.x, d.y);
      if (length == 0) continue;
      double angle = std::atan2(d.y, d.x);
      if (angle < 0) angle += std::numbers::pi;
      if (angle >= std::numbers::pi) angle -= std::numbers::pi;
      const cv::Point2d normal(-d.y / length, d.x / length);
      for (int side = -options.side_px; side <= options.side_px; ++side) {
        // The window's centre, (1.5, 1.5) from its top-left, on the contour point.
        const cv::Point at(static_cast<int>(std::lround(contour[i].x + side * normal.x - 1.5)),
                           static_cast<int>(std::lround(contour[i].y + side * normal.y - 1.5)));
        if (!inside.contains(at)) continue;
        const Appearance seen = AppearanceOf(grey.ptr<uint8_t>(at.y) + at.x, grey.step);
        if (seen.contrast >= options.min_contrast) samples.push_back({seen.code, angle, at});
      }
    }
  }
  return samples;
}

int LearnBoundary(const cv::Mat& rgb, const cv::Mat& mask, OrientationCatalog& catalog) {
  if (rgb.type() != CV_8UC3) throw std::invalid_argument("LearnBoundary: the view must be CV_8UC3 RGB");
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  const std::vector<BoundarySample> samples = SampleBoundary(grey, mask);
  for (const BoundarySample& s : samples) catalog.Add(s.code, s.angle_rad);
  return static_cast<int>(samples.size());
}

}  // namespace gazed::recognition
