#include "recognition/object_prototype.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <opencv2/imgproc.hpp>

namespace gazed::recognition {
namespace {

constexpr int kRounds = 3;
constexpr double kAreaShare = 0.25;  // of the canvas a view's mask fills once scaled

struct Aligned {
  cv::Mat rgb[4];  // CV_32FC3: as aligned, flipped about x, about y, about both
  cv::Mat mask[4];  // CV_32FC1 in [0, 1]
};

Aligned Align(const cv::Mat& rgb, const cv::Mat& mask, int size) {
  if (rgb.type() != CV_8UC3 || mask.type() != CV_8UC1 || rgb.size() != mask.size()) {
    throw std::invalid_argument("PrototypeOf: a view must be CV_8UC3 with a CV_8UC1 mask of its size");
  }
  const cv::Moments m = cv::moments(mask, true);
  if (m.m00 <= 0) throw std::invalid_argument("PrototypeOf: a view's mask is empty");
  const cv::Point2d centre(m.m10 / m.m00, m.m01 / m.m00);
  const double angle_deg = 0.5 * std::atan2(2 * m.mu11, m.mu20 - m.mu02) * 180 / CV_PI;
  const double scale = std::sqrt(kAreaShare * size * size / m.m00);
  cv::Mat warp = cv::getRotationMatrix2D(centre, angle_deg, scale);
  warp.at<double>(0, 2) += size / 2.0 - centre.x;
  warp.at<double>(1, 2) += size / 2.0 - centre.y;
  cv::Mat object, on, rgb_f, mask_f;
  rgb.copyTo(object, mask);  // black off the object
  cv::warpAffine(object, on, warp, {size, size}, cv::INTER_LINEAR);
  on.convertTo(rgb_f, CV_32FC3, 1.0 / 255);
  cv::warpAffine(mask, on, warp, {size, size}, cv::INTER_LINEAR);
  on.convertTo(mask_f, CV_32FC1, 1.0 / 255);
  Aligned a;
  const int codes[4] = {2, 0, 1, -1};  // 2: none; cv::flip's 0 (about x), 1 (about y), -1 (both)
  for (int k = 0; k < 4; ++k) {
    if (codes[k] == 2) {
      a.rgb[k] = rgb_f, a.mask[k] = mask_f;
    } else {
      cv::flip(rgb_f, a.rgb[k], codes[k]);
      cv::flip(mask_f, a.mask[k], codes[k]);
    }
  }
  return a;
}

}  // namespace

Prototype PrototypeOf(const std::vector<cv::Mat>& rgb, const std::vector<cv::Mat>& masks, int size) {
  if (rgb.empty() || rgb.size() != masks.size()) throw std::invalid_argument("PrototypeOf: needs views, each with its mask");
  std::vector<Aligned> views;
  for (size_t i = 0; i < rgb.size(); ++i) views.push_back(Align(rgb[i], masks[i], size));
  std::vector<int> flip(views.size(), 0);
  cv::Mat average, average_mask;
  const auto Average = [&] {
    average = cv::Mat::zeros(size, size, CV_32FC3);
    average_mask = cv::Mat::zeros(size, size, CV_32FC1);
    for (size_t i = 0; i < views.size(); ++i) average += views[i].rgb[flip[i]], average_mask += views[i].mask[flip[i]];
    average /= static_cast<double>(views.size());
    average_mask /= static_cast<double>(views.size());
  };
  Average();
  for (int round = 0; round < kRounds; ++round) {
    for (size_t i = 0; i < views.size(); ++i) {
      double nearest = std::numeric_limits<double>::infinity();
      for (int k = 0; k < 4; ++k) {
        const double d = cv::norm(views[i].rgb[k], average, cv::NORM_L1);
        if (d < nearest) nearest = d, flip[i] = k;
      }
    }
    Average();
  }
  Prototype p;
  double nearest = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < views.size(); ++i) {
    const double d = cv::norm(views[i].rgb[flip[i]], average, cv::NORM_L1);
    if (d < nearest) nearest = d, p.best = i;
  }
  average.convertTo(p.average_rgb, CV_8UC3, 255);
  average_mask.convertTo(p.average_mask, CV_8UC1, 255);
  return p;
}

}  // namespace gazed::recognition
