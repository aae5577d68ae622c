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

}  // namespace gazed::recognition::testing
