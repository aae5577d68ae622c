#include "headpose/skin_model.h"

#include <algorithm>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace gazed::headpose {
namespace {

constexpr int kHueBins = 30;
constexpr int kSatBins = 32;
const float kHueRange[] = {0, 180};
const float kSatRange[] = {0, 256};
const float* kRanges[] = {kHueRange, kSatRange};
const int kChannels[] = {0, 1};

}  // namespace

void SkinModel::Initialise(const cv::Mat& rgb, const cv::RotatedRect& outline, double inner_fraction) {
  cv::Mat hsv;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  cv::Mat mask = cv::Mat::zeros(rgb.size(), CV_8UC1);
  cv::RotatedRect inner = outline;
  inner.size.width *= static_cast<float>(inner_fraction);
  inner.size.height *= static_cast<float>(inner_fraction);
  cv::ellipse(mask, inner, cv::Scalar(255), cv::FILLED);
  // Very dark pixels have no reliable hue.
  cv::Mat bright;
  cv::inRange(hsv, cv::Scalar(0, 0, 40), cv::Scalar(180, 256, 256), bright);
  mask &= bright;
  if (cv::countNonZero(mask) == 0) return;
  const int sizes[] = {kHueBins, kSatBins};
  cv::Mat hist;
  cv::calcHist(&hsv, 1, kChannels, mask, hist, 2, sizes, kRanges);
  cv::GaussianBlur(hist, hist, cv::Size(5, 5), 1.0);
  // Scaled so that three quarters of the face's own pixels saturate: skin reads as skin
  // however its colours spread, and the cost of anything else stands out.
  cv::normalize(hist, hist, 0, 255, cv::NORM_MINMAX);
  cv::Mat back;
  cv::calcBackProject(&hsv, 1, kChannels, hist, back, kRanges);
  std::vector<unsigned char> values;
  for (int y = 0; y < mask.rows; ++y)
    for (int x = 0; x < mask.cols; ++x)
      if (mask.at<unsigned char>(y, x)) values.push_back(back.at<unsigned char>(y, x));
  std::nth_element(values.begin(), values.begin() + values.size() / 4, values.end());
  hist_ = hist * (255.0 / std::max<int>(1, values[values.size() / 4]));
}

cv::Mat SkinModel::Likelihood(const cv::Mat& rgb) const {
  if (hist_.empty()) return cv::Mat::zeros(rgb.size(), CV_8UC1);
  cv::Mat hsv, out;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  cv::calcBackProject(&hsv, 1, kChannels, hist_, out, kRanges);
  return out;
}

}  // namespace gazed::headpose
