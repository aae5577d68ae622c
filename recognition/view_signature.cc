#include "recognition/view_signature.h"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace gazed::recognition {

cv::Mat ColourHistogram(const cv::Mat& rgb, const cv::Mat& mask) {
  if (rgb.type() != CV_8UC3 || mask.type() != CV_8UC1 || rgb.size() != mask.size() || cv::countNonZero(mask) == 0) {
    throw std::invalid_argument("a view must be CV_8UC3 with a non-empty CV_8UC1 mask of its size");
  }
  // Only the mask's box is converted: the recogniser checks every proposal on every frame.
  const cv::Rect box = cv::boundingRect(mask);
  cv::Mat hsv, histogram;
  cv::cvtColor(rgb(box), hsv, cv::COLOR_RGB2HSV);
  const int channels[] = {0, 1}, sizes[] = {30, 16};
  const float hue[] = {0, 180}, saturation[] = {0, 256};
  const float* ranges[] = {hue, saturation};
  const cv::Mat on = mask(box);
  cv::calcHist(&hsv, 1, channels, on, histogram, 2, sizes, ranges);
  return histogram / cv::sum(histogram)[0];
}

ViewSignature SignatureOf(const cv::Mat& rgb, const cv::Mat& mask, const OrientationFilter& filter) {
  ViewSignature s;
  s.colour = ColourHistogram(rgb, mask);
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  const OrientationMap map = filter.Apply(grey);
  s.orientation.assign(kOrientationBins, 0);
  double total = 0;
  for (int y = 0; y < mask.rows; ++y) {
    for (int x = 0; x < mask.cols; ++x) {
      const float strength = map.strength.at<float>(y, x);
      if (!mask.at<uint8_t>(y, x) || strength <= 0) continue;
      const int bin = std::min(kOrientationBins - 1, static_cast<int>(map.angle.at<float>(y, x) / std::numbers::pi * kOrientationBins));
      s.orientation[static_cast<size_t>(bin)] += strength;
      total += strength;
    }
  }
  if (total > 0) {
    for (float& v : s.orientation) v = static_cast<float>(v / total);
  }

  double hu[7];
  cv::HuMoments(cv::moments(mask, true), hu);
  for (size_t i = 0; i < s.hu.size(); ++i) s.hu[i] = hu[i] == 0 ? 0 : -std::copysign(std::log10(std::abs(hu[i])), hu[i]);
  return s;
}

double ColourSimilarity(const cv::Mat& a, const cv::Mat& b) { return cv::compareHist(a, b, cv::HISTCMP_INTERSECT); }

double ColourSimilarity(const ViewSignature& a, const ViewSignature& b) { return ColourSimilarity(a.colour, b.colour); }

double OrientationSimilarity(const ViewSignature& a, const ViewSignature& b) {
  double best = 0;
  for (int shift = 0; shift < kOrientationBins; ++shift) {
    double sum = 0;
    for (int i = 0; i < kOrientationBins; ++i) {
      sum += std::min(a.orientation[static_cast<size_t>(i)], b.orientation[static_cast<size_t>((i + shift) % kOrientationBins)]);
    }
    best = std::max(best, sum);
  }
  return best;
}

double ShapeDistance(const ViewSignature& a, const ViewSignature& b) {
  double sum = 0;
  for (size_t i = 0; i < a.hu.size(); ++i) sum += (a.hu[i] - b.hu[i]) * (a.hu[i] - b.hu[i]);
  return std::sqrt(sum);
}

}  // namespace gazed::recognition
