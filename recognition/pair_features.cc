#include "recognition/pair_features.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "recognition/orientation_map.h"

namespace gazed::recognition {
namespace {

constexpr int kAngleBins = 12;     // 15 deg each over [0, pi)
constexpr int kColourClasses = 7;  // grey and six hues

// The bin of angle a (mod pi), and with `near_edges` the neighbouring bin if a is within a
// quarter bin of it.
std::vector<uint32_t> AngleBins(double a, bool near_edges) {
  a = std::fmod(a, std::numbers::pi);
  if (a < 0) a += std::numbers::pi;
  const double at = a / std::numbers::pi * kAngleBins;
  const int bin = std::min(kAngleBins - 1, static_cast<int>(at));
  std::vector<uint32_t> bins = {static_cast<uint32_t>(bin)};
  if (!near_edges) return bins;
  const double within = at - bin;
  if (within < 0.25) bins.push_back(static_cast<uint32_t>((bin + kAngleBins - 1) % kAngleBins));
  if (within > 0.75) bins.push_back(static_cast<uint32_t>((bin + 1) % kAngleBins));
  return bins;
}

}  // namespace

int ColourClass(const cv::Mat& rgb, cv::Point at) {
  const cv::Vec3b p = rgb.at<cv::Vec3b>(at);
  const int hi = std::max({p[0], p[1], p[2]}), lo = std::min({p[0], p[1], p[2]});
  if (hi < 40 || hi - lo < 0.25 * hi) return 0;
  double hue;  // degrees, as HSV's
  if (hi == p[0]) hue = 60.0 * (p[1] - p[2]) / (hi - lo);
  else if (hi == p[1]) hue = 120 + 60.0 * (p[2] - p[0]) / (hi - lo);
  else hue = 240 + 60.0 * (p[0] - p[1]) / (hi - lo);
  if (hue < 0) hue += 360;
  return 1 + std::min(5, static_cast<int>((hue + 30) / 60) % 6);  // red centred on 0
}

std::array<cv::Point, 3> QuarterPoints(const OrientedRegion& first, const OrientedRegion& second) {
  std::array<cv::Point, 3> points;
  for (int q = 1; q <= 3; ++q) {
    const cv::Point2f p = first.centre + (second.centre - first.centre) * (q / 4.0f);
    points[q - 1] = cv::Point(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
  }
  return points;
}

std::vector<PairKey> KeysOf(const OrientedRegion& first, const OrientedRegion& second, const cv::Mat& rgb, bool near_edges) {
  const cv::Point2f d = second.centre - first.centre;
  if (std::hypot(d.x, d.y) < 1) return {};
  uint32_t colours = 0;
  const cv::Rect image(0, 0, rgb.cols, rgb.rows);
  for (const cv::Point& p : QuarterPoints(first, second)) {
    if (!image.contains(p)) return {};
    colours = colours * kColourClasses + static_cast<uint32_t>(ColourClass(rgb, p));
  }
  std::vector<PairKey> keys;
  for (const uint32_t relative : AngleBins(second.angle_rad - first.angle_rad, near_edges)) {
    // Mod pi: the first region has no heading.
    for (const uint32_t direction : AngleBins(std::atan2(d.y, d.x) - first.angle_rad, near_edges)) {
      keys.push_back((relative * kAngleBins + direction) * (kColourClasses * kColourClasses * kColourClasses) + colours);
    }
  }
  return keys;
}

}  // namespace gazed::recognition
