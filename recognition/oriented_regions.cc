#include "recognition/oriented_regions.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "common/option_checks.h"

namespace gazed::recognition {
namespace {

struct Grown {
  std::vector<cv::Point> pixels;
  double cos2 = 0, sin2 = 0;  // sums of the double angles
};

double MeanAngle(const Grown& g) {
  const double a = 0.5 * std::atan2(g.sin2, g.cos2);
  return a < 0 ? a + std::numbers::pi : a;
}

OrientedRegion Describe(const Grown& g) {
  OrientedRegion r;
  r.area_px = static_cast<int>(g.pixels.size());
  r.angle_rad = MeanAngle(g);
  cv::Point2d sum(0, 0);
  for (const cv::Point& p : g.pixels) sum += cv::Point2d(p);
  r.centre = cv::Point2f(sum / r.area_px);
  const cv::Point2d along(std::cos(r.angle_rad), std::sin(r.angle_rad));
  double lo = 0, hi = 0;
  for (const cv::Point& p : g.pixels) {
    const double t = (cv::Point2d(p) - cv::Point2d(r.centre)).dot(along);
    lo = std::min(lo, t), hi = std::max(hi, t);
  }
  r.length_px = hi - lo + 1;
  r.box = cv::boundingRect(g.pixels);
  return r;
}

// Joins the broken pieces of one edge (thesis 5.12): see OrientedRegionOptions.
void Complete(std::vector<Grown>& grown, const OrientedRegionOptions& options) {
  const size_t n = grown.size();
  std::vector<OrientedRegion> described;
  for (const Grown& g : grown) described.push_back(Describe(g));
  std::vector<size_t> parent(n);
  for (size_t i = 0; i < n; ++i) parent[i] = i;
  const auto root = [&](size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  const double max_angle = options.complete_angle_deg * std::numbers::pi / 180;
  const auto off_line = [](const OrientedRegion& a, const cv::Point2f& p) {
    const cv::Point2d d(std::cos(a.angle_rad), std::sin(a.angle_rad)), v = cv::Point2d(p - a.centre);
    return std::abs(v.x * d.y - v.y * d.x);
  };
  for (size_t i = 0; i < n; ++i) {
    const OrientedRegion& a = described[i];
    for (size_t j = i + 1; j < n; ++j) {
      const OrientedRegion& b = described[j];
      if (OrientationDifference(a.angle_rad, b.angle_rad) > max_angle) continue;
      if (off_line(a, b.centre) > options.complete_offset_px || off_line(b, a.centre) > options.complete_offset_px) continue;
      // Along a's line, the gap between their ends (negative where they lie side by side,
      // as the two halves of a thick edge do).
      const cv::Point2d along(std::cos(a.angle_rad), std::sin(a.angle_rad));
      const double gap = std::abs(cv::Point2d(b.centre - a.centre).dot(along)) - (a.length_px + b.length_px) / 2;
      if (gap < options.complete_gap_px) parent[root(j)] = root(i);
    }
  }
  std::vector<Grown> joined;
  std::vector<int> into(n, -1);
  for (size_t i = 0; i < n; ++i) {
    const size_t r = root(i);
    if (into[r] < 0) {
      into[r] = static_cast<int>(joined.size());
      joined.emplace_back();
    }
    Grown& g = joined[static_cast<size_t>(into[r])];
    g.pixels.insert(g.pixels.end(), grown[i].pixels.begin(), grown[i].pixels.end());
    g.cos2 += grown[i].cos2;
    g.sin2 += grown[i].sin2;
  }
  grown = std::move(joined);
}

// Cuts each region longer than max_length_px into equal pieces along its line, each of its
// orientation: see OrientedRegionOptions.
void Cut(std::vector<Grown>& grown, double max_length_px) {
  std::vector<Grown> cut;
  for (Grown& g : grown) {
    const OrientedRegion r = Describe(g);
    const int n = static_cast<int>(std::ceil(r.length_px / max_length_px));
    if (n <= 1) {
      cut.push_back(std::move(g));
      continue;
    }
    const cv::Point2d along(std::cos(r.angle_rad), std::sin(r.angle_rad));
    double lo = 0;
    for (const cv::Point& p : g.pixels) lo = std::min(lo, (cv::Point2d(p) - cv::Point2d(r.centre)).dot(along));
    std::vector<Grown> pieces(static_cast<size_t>(n));
    for (const cv::Point& p : g.pixels) {
      const double t = (cv::Point2d(p) - cv::Point2d(r.centre)).dot(along) - lo;
      pieces[static_cast<size_t>(std::clamp(static_cast<int>(t * n / r.length_px), 0, n - 1))].pixels.push_back(p);
    }
    for (Grown& piece : pieces) {
      if (piece.pixels.empty()) continue;
      piece.cos2 = static_cast<double>(piece.pixels.size()) * std::cos(2 * r.angle_rad);
      piece.sin2 = static_cast<double>(piece.pixels.size()) * std::sin(2 * r.angle_rad);
      cut.push_back(std::move(piece));
    }
  }
  grown = std::move(cut);
}

}  // namespace

bool OrientedRegionOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.InRange("max_angle_deg", max_angle_deg, 1e-6, 90.0);
  check.InRange("min_area_px", min_area_px, 1, 1 << 30);
  check.InRange("max_regions", max_regions, 1, 1 << 30);
  check.AtLeast("complete_gap_px", complete_gap_px, 0.0);
  check.InRange("complete_angle_deg", complete_angle_deg, 0.0, 90.0);
  check.AtLeast("complete_offset_px", complete_offset_px, 0.0);
  check.AtLeast("max_length_px", max_length_px, 0.0);
  return check.Done(error);
}

OrientedRegions GrowOrientedRegions(const OrientationMap& map, const OrientedRegionOptions& options) {
  if (std::string why; !options.IsValid(&why)) throw std::invalid_argument("OrientedRegionOptions: " + why);
  if (map.angle.type() != CV_32FC1 || map.strength.type() != CV_32FC1 || map.angle.size() != map.strength.size()) {
    throw std::invalid_argument("GrowOrientedRegions: the map's angle and strength must be CV_32FC1 of one size");
  }
  const double max_step = options.max_angle_deg * std::numbers::pi / 180;
  cv::Mat taken = map.strength <= 0;  // 255 where there is nothing to grow into
  std::vector<Grown> grown;
  std::vector<cv::Point> frontier;
  for (int y = 0; y < map.angle.rows; ++y) {
    for (int x = 0; x < map.angle.cols; ++x) {
      if (taken.at<uint8_t>(y, x)) continue;
      Grown g;
      frontier.assign(1, {x, y});
      taken.at<uint8_t>(y, x) = 255;
      while (!frontier.empty()) {
        const cv::Point p = frontier.back();
        frontier.pop_back();
        const double a = map.angle.at<float>(p);
        g.pixels.push_back(p);
        g.cos2 += std::cos(2 * a);
        g.sin2 += std::sin(2 * a);
        const double mean = MeanAngle(g);
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const cv::Point q(p.x + dx, p.y + dy);
            if (q.x < 0 || q.y < 0 || q.x >= taken.cols || q.y >= taken.rows || taken.at<uint8_t>(q)) continue;
            if (OrientationDifference(map.angle.at<float>(q), mean) > max_step) continue;
            taken.at<uint8_t>(q) = 255;
            frontier.push_back(q);
          }
        }
      }
      if (static_cast<int>(g.pixels.size()) >= options.min_area_px) grown.push_back(std::move(g));
    }
  }
  if (options.complete_gap_px > 0) Complete(grown, options);
  const auto largest_first = [](const Grown& a, const Grown& b) { return a.pixels.size() > b.pixels.size(); };
  std::stable_sort(grown.begin(), grown.end(), largest_first);
  OrientedRegions out;
  out.min_area_px = options.min_area_px;
  if (static_cast<int>(grown.size()) > options.max_regions) {
    // The threshold rises past the first region that does not fit; regions the size of it go too.
    out.min_area_px = static_cast<int>(grown[options.max_regions].pixels.size()) + 1;
    while (!grown.empty() && static_cast<int>(grown.back().pixels.size()) < out.min_area_px) grown.pop_back();
  }
  // After the threshold: the pieces of the edges kept are not what a busy scene has too many of.
  if (options.max_length_px > 0) {
    Cut(grown, options.max_length_px);
    std::stable_sort(grown.begin(), grown.end(), largest_first);
  }
  out.labels = cv::Mat::zeros(map.angle.size(), CV_32SC1);
  for (size_t i = 0; i < grown.size(); ++i) {
    for (const cv::Point& p : grown[i].pixels) out.labels.at<int>(p) = static_cast<int>(i) + 1;
    out.regions.push_back(Describe(grown[i]));
  }
  return out;
}

}  // namespace gazed::recognition
