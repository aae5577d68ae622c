#pragma once

#include <cmath>
#include <numbers>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "recognition/boundary_samples.h"
#include "recognition/orientation_catalog.h"

namespace gazed::recognition::testing {

/// A grey view and the mask of the one object in it, as a poke would give.
struct SyntheticView {
  cv::Mat grey, mask;
};

/// An object on a background, as a poked view might look: a polygon or an ellipse at any
/// angle and either contrast, on a mottled background, blurred by optics and noisy.
inline SyntheticView RenderView(cv::RNG& rng, cv::Size size = {160, 120}) {
  const double background = rng.uniform(30.0, 220.0);
  const double object = background + (rng.uniform(0, 2) ? 1 : -1) * rng.uniform(25.0, 120.0);
  cv::Mat image(size, CV_32FC1, cv::Scalar(background));
  for (int i = 0; i < 20; ++i) {  // faint mottling
    cv::circle(image, {rng.uniform(0, size.width), rng.uniform(0, size.height)}, rng.uniform(3, 15),
               cv::Scalar(background + rng.uniform(-10.0, 10.0)), cv::FILLED, cv::LINE_AA);
  }
  cv::Mat mask = cv::Mat::zeros(size, CV_8UC1);
  const cv::Point2f centre(size.width / 2.0f + rng.uniform(-15.f, 15.f), size.height / 2.0f + rng.uniform(-10.f, 10.f));
  const float radius = rng.uniform(15.f, 40.f), turn = rng.uniform(0.f, static_cast<float>(std::numbers::pi));
  if (rng.uniform(0, 3) == 0) {
    cv::ellipse(mask, cv::RotatedRect(centre, {2 * radius, rng.uniform(1.f, 2.f) * radius}, turn * 57.3f), cv::Scalar(255), cv::FILLED);
  } else {
    std::vector<cv::Point> polygon;
    const int corners = rng.uniform(3, 7);
    for (int k = 0; k < corners; ++k) {
      const double a = turn + 2 * std::numbers::pi * (k + rng.uniform(-0.2, 0.2)) / corners;
      polygon.emplace_back(cv::Point(centre + cv::Point2f(radius * std::cos(a), radius * std::sin(a))));
    }
    cv::fillConvexPoly(mask, polygon, cv::Scalar(255));
  }
  image.setTo(cv::Scalar(object), mask);
  cv::GaussianBlur(image, image, {0, 0}, rng.uniform(0.4, 1.0));
  cv::Mat noise(size, CV_32FC1);
  rng.fill(noise, cv::RNG::NORMAL, 0, rng.uniform(1.0, 5.0));
  image += noise;
  SyntheticView view{cv::Mat(), mask};
  image.convertTo(view.grey, CV_8UC1);
  return view;
}

/// Figure 4-9's test image, after Freeman and Adelson: a disc and a square on a plain
/// ground, 64x64, and the true orientation of their outlines.
inline cv::Mat DiscAndSquare() {
  cv::Mat image(64, 64, CV_8UC1, cv::Scalar(60));
  cv::circle(image, {20, 32}, 12, cv::Scalar(190), cv::FILLED, cv::LINE_AA);
  cv::rectangle(image, cv::Rect(38, 20, 20, 24), cv::Scalar(190), cv::FILLED);
  return image;
}

/// A catalog taught by `views` synthetic poked views, as the robot's pokes would teach it.
inline OrientationCatalog TaughtCatalog(int views, uint64_t seed = 7) {
  cv::RNG rng(seed);
  OrientationCatalog catalog;
  for (int i = 0; i < views; ++i) {
    const SyntheticView view = RenderView(rng);
    for (const BoundarySample& s : SampleBoundary(view.grey, view.mask)) catalog.Add(s.code, s.angle_rad);
  }
  return catalog;
}

// Poked views in colour (figure 5-4's objects): nested squares on a table.
inline const cv::Scalar kTable(110, 105, 100), kYellow(230, 200, 40), kPurple(120, 40, 150), kRed(200, 40, 40), kGreen(40, 160, 70);

// Squares of `sides` (outermost first), centred on `centre`, turned and scaled; the mask
// is the outermost one.
inline void DrawNested(cv::Mat& rgb, cv::Mat* mask, const std::vector<std::pair<double, cv::Scalar>>& sides, cv::Point2f centre,
                double angle_deg, double scale) {
  for (size_t k = 0; k < sides.size(); ++k) {
    const cv::RotatedRect square(centre, cv::Size2f(static_cast<float>(sides[k].first * scale), static_cast<float>(sides[k].first * scale)),
                                 static_cast<float>(angle_deg));
    cv::Point2f corners[4];
    square.points(corners);
    std::vector<cv::Point> polygon(corners, corners + 4);
    cv::fillConvexPoly(rgb, polygon, sides[k].second, cv::LINE_AA);
    if (mask && k == 0) cv::fillConvexPoly(*mask, polygon, cv::Scalar(255));
  }
}

inline const std::vector<std::pair<double, cv::Scalar>> kCube = {{64, kYellow}, {26, kPurple}};
inline const std::vector<std::pair<double, cv::Scalar>> kTile = {{60, kGreen}, {34, kRed}, {14, kYellow}};

// Figure 5-4's scene: a Mondrian of coloured rectangles, and distractors.
inline cv::Mat Mondrian(unsigned seed) {
  cv::Mat rgb(240, 320, CV_8UC3, kTable);
  cv::RNG rng(seed);
  for (int i = 0; i < 14; ++i) {
    const cv::Rect box(rng.uniform(0, 300), rng.uniform(0, 220), rng.uniform(15, 60), rng.uniform(15, 60));
    cv::rectangle(rgb, box, cv::Scalar(rng.uniform(30, 230), rng.uniform(30, 230), rng.uniform(30, 230)), cv::FILLED);
  }
  return rgb;
}

inline cv::Mat Noisy(cv::Mat rgb, unsigned seed) {
  cv::Mat noise(rgb.size(), CV_16SC3);
  cv::RNG(seed).fill(noise, cv::RNG::NORMAL, 0, 3);
  cv::Mat out;
  rgb.convertTo(out, CV_16SC3);
  out += noise;
  out.convertTo(out, CV_8UC3);
  cv::GaussianBlur(out, out, {0, 0}, 0.7);
  return out;
}

/// A view of `sides` alone on the table, as a poke would give it, and its mask.
struct ColourView {
  cv::Mat rgb, mask;
};
inline ColourView PokedView(const std::vector<std::pair<double, cv::Scalar>>& sides, cv::Point2f centre, double angle_deg,
                            double scale, unsigned seed) {
  ColourView view{cv::Mat(240, 320, CV_8UC3, kTable), cv::Mat::zeros(240, 320, CV_8UC1)};
  DrawNested(view.rgb, &view.mask, sides, centre, angle_deg, scale);
  view.rgb = Noisy(view.rgb, seed);
  return view;
}

}  // namespace gazed::recognition::testing
