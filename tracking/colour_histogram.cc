#include "tracking/colour_histogram.h"

#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace gazed::tracking {
namespace {

constexpr int kMinSaturation = 40, kMinValue = 40;

}  // namespace

int ColourHistogram::BinOf(const cv::Vec3b& hsv) {
  if (hsv[1] < kMinSaturation || hsv[2] < kMinValue) return -1;
  const int hue = std::min(kHueBins - 1, hsv[0] * kHueBins / 180);
  const int saturation = std::min(kSaturationBins - 1, (hsv[1] - kMinSaturation) * kSaturationBins / (256 - kMinSaturation));
  return hue * kSaturationBins + saturation;
}

ColourHistogram ColourHistogram::Of(const cv::Mat& rgb, const cv::Rect& region) {
  cv::Mat hsv;
  cv::cvtColor(rgb(region & cv::Rect(0, 0, rgb.cols, rgb.rows)), hsv, cv::COLOR_RGB2HSV);
  std::vector<float> bins(kHueBins * kSaturationBins, 0.f);
  double total = 0;
  for (int r = 0; r < hsv.rows; ++r) {
    for (int c = 0; c < hsv.cols; ++c) {
      const int bin = BinOf(hsv.at<cv::Vec3b>(r, c));
      if (bin < 0) continue;
      bins[bin] += 1;
      total += 1;
    }
  }
  if (total > 0) {
    for (float& b : bins) b = static_cast<float>(b / total);
  }
  return FromBins(std::move(bins));
}

ColourHistogram ColourHistogram::FromBins(std::vector<float> bins) {
  if (bins.size() != static_cast<size_t>(kHueBins * kSaturationBins)) {
    throw std::invalid_argument("a colour histogram has " + std::to_string(kHueBins * kSaturationBins) +
                                " bins, not " + std::to_string(bins.size()));
  }
  ColourHistogram histogram;
  histogram.bins_ = std::move(bins);
  return histogram;
}

double ColourHistogram::Similarity(const ColourHistogram& other) const {
  if (empty() || other.empty()) return 0;
  double sum = 0;
  for (size_t i = 0; i < bins_.size(); ++i) sum += std::sqrt(static_cast<double>(bins_[i]) * other.bins_[i]);
  return std::min(1.0, sum);
}

std::optional<HistogramMatch> FindByHistogram(const cv::Mat& rgb, const ColourHistogram& histogram,
                                              const cv::Rect& window, int patch_px) {
  const cv::Rect region = window & cv::Rect(0, 0, rgb.cols, rgb.rows);
  if (region.empty() || histogram.empty()) return std::nullopt;
  cv::Mat hsv;
  cv::cvtColor(rgb(region), hsv, cv::COLOR_RGB2HSV);
  cv::Mat likelihood(hsv.size(), CV_32F);
  for (int r = 0; r < hsv.rows; ++r) {
    for (int c = 0; c < hsv.cols; ++c) {
      const int bin = ColourHistogram::BinOf(hsv.at<cv::Vec3b>(r, c));
      likelihood.at<float>(r, c) = bin < 0 ? 0.f : histogram.bins()[bin];
    }
  }
  cv::boxFilter(likelihood, likelihood, -1, cv::Size(patch_px, patch_px));
  double best;
  cv::Point at;
  cv::minMaxLoc(likelihood, nullptr, &best, nullptr, &at);
  if (best <= 0) return std::nullopt;
  // The box filter has a plateau over a blob larger than the patch: take its centroid.
  const cv::Rect near = cv::Rect(at.x - patch_px, at.y - patch_px, 2 * patch_px + 1, 2 * patch_px + 1) &
                        cv::Rect(0, 0, likelihood.cols, likelihood.rows);
  const cv::Moments plateau = cv::moments(likelihood(near) >= 0.9 * best, true);
  HistogramMatch match;
  match.pixel = cv::Point2d(plateau.m10 / plateau.m00 + near.x + region.x, plateau.m01 / plateau.m00 + near.y + region.y);
  const cv::Rect patch(static_cast<int>(match.pixel.x) - patch_px / 2, static_cast<int>(match.pixel.y) - patch_px / 2,
                       patch_px, patch_px);
  match.similarity = ColourHistogram::Of(rgb, patch).Similarity(histogram);
  return match;
}

}  // namespace gazed::tracking
