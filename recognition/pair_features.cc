#include "recognition/pair_features.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "recognition/orientation_map.h"

namespace gazed::recognition {
namespace {

constexpr int kAngleBins = 12;     // 15 deg each over [0, pi)
constexpr int kColourClasses = 7;  // grey and six hues
// A learned pair's quarter point this near a hue class's boundary enters both classes.
constexpr double kHueMarginDeg = 5;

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

// The colour class of `p` (ColourClass), and with `near_edges` the neighbouring one if its
// hue is within kHueMarginDeg of the boundary between them: classes[0 .. return value).
// Orange (the hue of a brown table too) lies on red's boundary with yellow, and shading
// and a camera's noise push it either way.
int ColourClasses(const cv::Vec3b& p, bool near_edges, std::array<uint32_t, 2>& classes) {
  const int hi = std::max({p[0], p[1], p[2]}), lo = std::min({p[0], p[1], p[2]});
  if (hi < 40 || hi - lo < 0.25 * hi) {
    classes[0] = 0;
    return 1;
  }
  double hue;  // degrees, as HSV's
  if (hi == p[0]) hue = 60.0 * (p[1] - p[2]) / (hi - lo);
  else if (hi == p[1]) hue = 120 + 60.0 * (p[2] - p[0]) / (hi - lo);
  else hue = 240 + 60.0 * (p[0] - p[1]) / (hi - lo);
  const double at = std::fmod(hue + 30 + 360, 360) / 60;  // red centred on 0
  const int hue_class = std::min(5, static_cast<int>(at));
  classes[0] = static_cast<uint32_t>(1 + hue_class);
  if (!near_edges) return 1;
  const double within = (at - hue_class) * 60;  // degrees past the class's lower boundary
  if (within < kHueMarginDeg) classes[1] = static_cast<uint32_t>(1 + (hue_class + 5) % 6);
  else if (within > 60 - kHueMarginDeg) classes[1] = static_cast<uint32_t>(1 + (hue_class + 1) % 6);
  else return 1;
  return 2;
}

}  // namespace

int ColourClass(const cv::Mat& rgb, cv::Point at) {
  std::array<uint32_t, 2> classes;
  ColourClasses(rgb.at<cv::Vec3b>(at), false, classes);
  return static_cast<int>(classes[0]);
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
  const cv::Rect image(0, 0, rgb.cols, rgb.rows);
  std::array<std::array<uint32_t, 2>, 3> colour;  // each quarter point's classes
  std::array<size_t, 3> classes{};
  const std::array<cv::Point, 3> quarters = QuarterPoints(first, second);
  for (size_t q = 0; q < quarters.size(); ++q) {
    if (!image.contains(quarters[q])) return keys;
    classes[q] = static_cast<size_t>(ColourClasses(rgb.at<cv::Vec3b>(quarters[q]), near_edges, colour[q]));
  }
  std::array<uint32_t, 2> relative, direction;
  const int relatives = AngleBins(second.angle_rad - first.angle_rad, near_edges, relative);
  // Mod pi: the first region has no heading.
  const int directions = AngleBins(std::atan2(d.y, d.x) - first.angle_rad, near_edges, direction);
  for (int r = 0; r < relatives; ++r) {
    for (int k = 0; k < directions; ++k) {
      const uint32_t angles = relative[static_cast<size_t>(r)] * kAngleBins + direction[static_cast<size_t>(k)];
      for (size_t a = 0; a < classes[0]; ++a) {
        for (size_t b = 0; b < classes[1]; ++b) {
          for (size_t c = 0; c < classes[2]; ++c) {
            const uint32_t colours = (colour[0][a] * kColourClasses + colour[1][b]) * kColourClasses + colour[2][c];
            keys.key[static_cast<size_t>(keys.count++)] = angles * (kColourClasses * kColourClasses * kColourClasses) + colours;
          }
        }
      }
    }
  }
  return keys;
}

}  // namespace gazed::recognition
