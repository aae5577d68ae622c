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
// quarter bin of it: bins[0 .. return value).
int AngleBins(double a, bool near_edges, std::array<uint32_t, 2>& bins) {
  a = std::fmod(a, std::numbers::pi);
  if (a < 0) a += std::numbers::pi;
  const double at = a / std::numbers::pi * kAngleBins;
  const int bin = std::min(kAngleBins - 1, static_cast<int>(at));
  bins[0] = static_cast<uint32_t>(bin);
  if (!near_edges) return 1;
  const double within = at - bin;
  if (within < 0.25) bins[1] = static_cast<uint32_t>((bin + kAngleBins - 1) % kAngleBins);
  else if (within > 0.75) bins[1] = static_cast<uint32_t>((bin + 1) % kAngleBins);
  else return 1;
  return 2;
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

PairKeys KeysOf(const OrientedRegion& first, const OrientedRegion& second, const cv::Mat& rgb, bool near_edges) {
  PairKeys keys;
  const cv::Point2f d = second.centre - first.centre;
  if (std::hypot(d.x, d.y) < 1) return keys;
  uint32_t colours = 0;
  const cv::Rect image(0, 0, rgb.cols, rgb.rows);
  for (const cv::Point& p : QuarterPoints(first, second)) {
    if (!image.contains(p)) return keys;
    colours = colours * kColourClasses + static_cast<uint32_t>(ColourClass(rgb, p));
  }
  std::array<uint32_t, 2> relative, direction;
  const int relatives = AngleBins(second.angle_rad - first.angle_rad, near_edges, relative);
  // Mod pi: the first region has no heading.
  const int directions = AngleBins(std::atan2(d.y, d.x) - first.angle_rad, near_edges, direction);
  for (int r = 0; r < relatives; ++r) {
    for (int k = 0; k < directions; ++k) {
      keys.key[static_cast<size_t>(keys.count++)] =
          (relative[static_cast<size_t>(r)] * kAngleBins + direction[static_cast<size_t>(k)]) *
              (kColourClasses * kColourClasses * kColourClasses) + colours;
    }
  }
  return keys;
}

}  // namespace gazed::recognition
