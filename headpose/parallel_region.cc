#include "headpose/parallel_region.h"

#include <cmath>
#include <stdexcept>

#include "common/option_checks.h"
#include "common/units.h"

namespace gazed::headpose {
namespace {

cv::Point2d ToOutline(const cv::RotatedRect& e, const cv::Point2d& p) {
  const double a = Rad(e.angle);
  const double dx = p.x - e.center.x, dy = p.y - e.center.y;
  return {(std::cos(a) * dx + std::sin(a) * dy) / (e.size.width / 2.0),
          (-std::sin(a) * dx + std::cos(a) * dy) / (e.size.height / 2.0)};
}

cv::Point2d FromOutline(const cv::RotatedRect& e, const cv::Point2d& q) {
  const double a = Rad(e.angle);
  const double u = q.x * e.size.width / 2.0, v = q.y * e.size.height / 2.0;
  return {e.center.x + std::cos(a) * u - std::sin(a) * v, e.center.y + std::sin(a) * u + std::cos(a) * v};
}

}  // namespace

bool ParallelRegionOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.Require(extent > 0 && extent <= 1, "extent", extent, "in (0, 1]");
  check.AtLeast("min_flow_px", min_flow_px, 0);
  check.InRange("smoothing", smoothing, 0.0, 1.0);
  check.AtLeast("max_offset", max_offset, 0);
  return check.Done(error);
}

ParallelRegion::ParallelRegion(const ParallelRegionOptions& options) : options_(options) {
  if (std::string error; !options.IsValid(&error)) throw std::invalid_argument("parallel region options: " + error);
}

void ParallelRegion::Update(const std::vector<cv::Point2f>& prev, const std::vector<cv::Point2f>& cur,
                            const cv::RotatedRect& outline_prev, const cv::RotatedRect& outline_cur) {
  if (options_.max_offset <= 0 || prev.empty() || prev.size() != cur.size()) return;  // held on the centre
  const cv::Point2d shift = outline_cur.center - outline_prev.center;
  double sum_w = 0, sum_flow = 0;
  cv::Point2d peak(0, 0);
  for (size_t i = 0; i < cur.size(); ++i) {
    const cv::Point2d flow = cv::Point2d(cur[i] - prev[i]) - shift;
    const double w = flow.dot(flow);
    sum_flow += std::sqrt(w);
    sum_w += w;
    peak += w * cv::Point2d(cur[i]);
  }
  if (sum_flow / static_cast<double>(cur.size()) < options_.min_flow_px || sum_w <= 0) return;
  const cv::Point2d q = ToOutline(outline_cur, peak / sum_w);
  offset_ += options_.smoothing * (q - offset_);
  const double r = std::hypot(offset_.x, offset_.y);
  if (r > options_.max_offset) offset_ *= options_.max_offset / r;
}

cv::Point2f ParallelRegion::Centre(const cv::RotatedRect& outline) const {
  return cv::Point2f(FromOutline(outline, offset_));
}

double ParallelRegion::Radius(const cv::RotatedRect& outline) const {
  return options_.extent * outline.size.width / 2.0;
}

bool ParallelRegion::Contains(const cv::RotatedRect& outline, const cv::Point2f& p) const {
  const cv::Point2f d = p - Centre(outline);
  return std::hypot(d.x, d.y) <= Radius(outline);
}

}  // namespace gazed::headpose
