#include "headpose/head_outline.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "common/option_checks.h"
#include "common/units.h"

namespace gazed::headpose {
namespace {

struct Probe {
  cv::Point2f hit;
  double length;
  double angle;
};

// Walks from `origin` along each direction until the mask ends. With a `prior` outline,
// to the last end of the mask within `reach` times the prior's radius instead, so holes
// (eyes, shadow) do not stop it.
std::vector<Probe> SendProbes(const cv::Mat& mask, cv::Point2f origin, const HeadOutlineOptions& options,
                              const cv::RotatedRect* prior = nullptr, double reach = 1) {
  std::vector<Probe> probes;
  const bool outermost = prior != nullptr;
  for (int i = 0; i < options.num_probes; ++i) {
    const double a = 2 * kPi * i / options.num_probes;
    const double dx = std::cos(a), dy = std::sin(a);
    const double max_r =
        outermost ? reach / std::max(1e-6, EllipseRadius(*prior, origin + cv::Point2f(static_cast<float>(dx),
                                                                                      static_cast<float>(dy))))
                  : options.max_probe_px;
    bool inside = true, found = false;
    Probe last{};
    for (double r = 1; r <= max_r; r += 1) {
      const int x = static_cast<int>(std::lround(origin.x + r * dx));
      const int y = static_cast<int>(std::lround(origin.y + r * dy));
      if (x < 0 || y < 0 || x >= mask.cols || y >= mask.rows) break;
      const bool on = mask.at<unsigned char>(y, x) != 0;
      if (inside && !on) {
        last = {cv::Point2f(static_cast<float>(x), static_cast<float>(y)), r, a};
        found = true;
        if (!outermost) break;
      }
      inside = on;
    }
    // Still on the mask at the end of its reach: with `outermost` the outline is at least
    // that far, so the probe reports its reach and a small outline can grow.
    if (outermost && inside) {
      const double r = max_r;
      last = {cv::Point2f(static_cast<float>(origin.x + r * dx), static_cast<float>(origin.y + r * dy)), r, a};
      found = true;
    }
    if (found) probes.push_back(last);
  }
  return probes;
}

double FitError(const cv::RotatedRect& e, const std::vector<cv::Point2f>& pts) {
  double sum = 0;
  for (const auto& p : pts) {
    const double d = EllipseRadius(e, p) - 1;
    sum += d * d;
  }
  return pts.empty() ? 1 : std::sqrt(sum / static_cast<double>(pts.size()));
}

HeadOutline FitOutline(const std::vector<cv::Point2f>& hits, cv::Point2f origin, const HeadOutlineOptions& options,
                       double reference_deg) {
  HeadOutline out;
  out.probe_origin = origin;
  out.hits = hits;
  if (hits.size() < 6) return out;
  out.ellipse = UprightEllipse(cv::fitEllipse(hits), reference_deg);
  out.fit_error = FitError(out.ellipse, hits);
  out.ellipse = HeadShaped(out.ellipse, options.max_aspect);
  out.valid = out.fit_error <= options.max_fit_error && out.ellipse.size.width / 2 >= options.min_semi_axis_px &&
              std::isfinite(out.ellipse.center.x) && out.ellipse.size.height < 3 * out.ellipse.size.width &&
              std::abs(out.ellipse.angle) <= options.max_tilt_deg;
  return out;
}

// Drops probes that run much longer than the median: they went down into the body.
std::vector<cv::Point2f> DropWanderers(const std::vector<Probe>& probes, double ratio) {
  std::vector<double> lengths;
  for (const auto& p : probes) lengths.push_back(p.length);
  std::vector<cv::Point2f> kept;
  if (lengths.empty()) return kept;
  std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
  const double median = lengths[lengths.size() / 2];
  for (const auto& p : probes)
    if (p.length <= ratio * median) kept.push_back(p.hit);
  return kept;
}

}  // namespace

double EllipseRadius(const cv::RotatedRect& e, const cv::Point2f& p) {
  const double a = Rad(e.angle);
  const double dx = p.x - e.center.x, dy = p.y - e.center.y;
  const double u = std::cos(a) * dx + std::sin(a) * dy;
  const double v = -std::sin(a) * dx + std::cos(a) * dy;
  const double su = std::max(e.size.width / 2.0, 1e-6), sv = std::max(e.size.height / 2.0, 1e-6);
  return std::sqrt(u * u / (su * su) + v * v / (sv * sv));
}

cv::RotatedRect UprightEllipse(const cv::RotatedRect& e, double reference_deg) {
  cv::RotatedRect r = e;
  if (r.size.width > r.size.height) {
    std::swap(r.size.width, r.size.height);
    r.angle += 90;
  }
  while (r.angle - reference_deg > 90) r.angle -= 180;
  while (r.angle - reference_deg <= -90) r.angle += 180;
  return r;
}

cv::RotatedRect HeadShaped(const cv::RotatedRect& e, double max_aspect) {
  const float height = static_cast<float>(max_aspect) * e.size.width;
  if (e.size.height <= height) return e;
  // Move the centre up the head's axis (the top stays) by half the height cut.
  const double a = Rad(e.angle), cut = (e.size.height - height) / 2;
  const cv::Point2f centre(static_cast<float>(e.center.x + std::sin(a) * cut), static_cast<float>(e.center.y - std::cos(a) * cut));
  return {centre, cv::Size2f(e.size.width, height), e.angle};
}

bool HeadOutlineOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.AtLeast("num_probes", num_probes, 5);
  check.Positive("max_probe_px", max_probe_px);
  check.AtLeast("wander_ratio", wander_ratio, 1);
  check.Positive("max_fit_error", max_fit_error);
  check.Positive("min_semi_axis_px", min_semi_axis_px);
  check.InRange("max_tilt_deg", max_tilt_deg, 0, 90);
  check.AtLeast("max_aspect", max_aspect, 1);
  return check.Done(error);
}

HeadOutline FindHeadOutline(const cv::Mat& body_mask, const HeadOutlineOptions& options) {
  const cv::Rect box = cv::boundingRect(body_mask);
  if (box.area() == 0) return {};
  // Start near the top of the body: at the centroid of a band as deep as the top quarter
  // of the body is wide on average (about a head's width).
  const cv::Mat top_quarter = body_mask(cv::Rect(box.x, box.y, box.width, std::max(1, box.height / 4)));
  const double head_width = cv::countNonZero(top_quarter) / static_cast<double>(top_quarter.rows);
  const int band = std::clamp(static_cast<int>(head_width), 2, box.height);
  const cv::Moments top = cv::moments(body_mask(cv::Rect(box.x, box.y, box.width, band)), true);
  if (top.m00 <= 0) return {};
  const cv::Point2f origin(static_cast<float>(box.x + top.m10 / top.m00), static_cast<float>(box.y + top.m01 / top.m00));
  HeadOutline first = FitOutline(DropWanderers(SendProbes(body_mask, origin, options), options.wander_ratio), origin,
                                 options, 0);
  if (first.hits.size() < 6) return first;
  const cv::Point2f centre = first.ellipse.center;
  if (centre.x < 0 || centre.y < 0 || centre.x >= body_mask.cols || centre.y >= body_mask.rows ||
      body_mask.at<unsigned char>(cv::Point(centre)) == 0)
    return first;
  return RefineHeadOutline(body_mask, first.ellipse, 0.5, options);
}

HeadOutline RefineHeadOutline(const cv::Mat& mask, const cv::RotatedRect& predicted, double max_deviation,
                              const HeadOutlineOptions& options) {
  const double down = Rad(predicted.angle + 90);  // the head's axis towards the body
  std::vector<Probe> probes;
  std::vector<double> ratios;
  for (const auto& probe : SendProbes(mask, predicted.center, options, &predicted, 1 + max_deviation)) {
    const double ratio = EllipseRadius(predicted, probe.hit);
    // Probes below the head that run long have wandered onto the body.
    const bool towards_body = std::cos(probe.angle - down) > std::cos(Rad(50));
    if (std::abs(ratio - 1) > max_deviation || (towards_body && ratio > 1.05)) continue;
    probes.push_back(probe);
    ratios.push_back(ratio);
  }
  if (ratios.empty()) return {};
  std::vector<double> sorted = ratios;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double median = sorted[sorted.size() / 2];
  std::vector<cv::Point2f> kept;
  for (size_t i = 0; i < probes.size(); ++i)
    if (std::abs(ratios[i] - median) <= 0.12) kept.push_back(probes[i].hit);
  return FitOutline(kept, predicted.center, options, predicted.angle);
}

}  // namespace gazed::headpose
