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
// The ring of surroundings whose colours count against skin, in outline sizes.
constexpr float kRingInner = 1.25f;
constexpr float kRingOuter = 1.8f;

cv::RotatedRect Scaled(const cv::RotatedRect& e, float k) { return {e.center, e.size * k, e.angle}; }

// The normalised, smoothed hue/saturation histogram of `hsv` under `mask`; empty if the
// mask is.
cv::Mat Histogram(const cv::Mat& hsv, const cv::Mat& mask) {
  if (cv::countNonZero(mask) == 0) return {};
  const int sizes[] = {kHueBins, kSatBins};
  cv::Mat hist;
  cv::calcHist(&hsv, 1, kChannels, mask, hist, 2, sizes, kRanges);
  cv::GaussianBlur(hist, hist, cv::Size(5, 5), 1.0);
  return hist / cv::sum(hist)[0];
}

// `hist` scaled so that three quarters of the face's own pixels (`face` of `hsv`)
// saturate: skin reads as skin however its colours spread, and anything else stands out.
cv::Mat SaturatingOnFace(const cv::Mat& hist, const cv::Mat& hsv, const cv::Mat& face) {
  cv::Mat scaled;
  cv::normalize(hist, scaled, 0, 255, cv::NORM_MINMAX);
  cv::Mat back;
  cv::calcBackProject(&hsv, 1, kChannels, scaled, back, kRanges);
  std::vector<unsigned char> values;
  for (int y = 0; y < face.rows; ++y)
    for (int x = 0; x < face.cols; ++x)
      if (face.at<unsigned char>(y, x)) values.push_back(back.at<unsigned char>(y, x));
  std::nth_element(values.begin(), values.begin() + values.size() / 4, values.end());
  return scaled * (255.0 / std::max<int>(1, values[values.size() / 4]));
}

cv::Mat BackProject(const cv::Mat& hist, const cv::Mat& rgb) {
  if (hist.empty()) return cv::Mat::zeros(rgb.size(), CV_8UC1);
  cv::Mat hsv, out;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  cv::calcBackProject(&hsv, 1, kChannels, hist, out, kRanges);
  return out;
}

}  // namespace

void SkinModel::Initialise(const cv::Mat& rgb_frame, const cv::RotatedRect& outline_in_frame, double inner_fraction) {
  // Only the ring's bounding box matters: everything is computed there.
  const cv::Rect roi = cv::Rect(Scaled(outline_in_frame, kRingOuter).boundingRect()) & cv::Rect(0, 0, rgb_frame.cols, rgb_frame.rows);
  if (roi.area() == 0) return;
  const cv::Mat rgb = rgb_frame(roi);
  cv::RotatedRect outline = outline_in_frame;
  outline.center -= cv::Point2f(roi.tl());
  cv::Mat hsv;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  // Very dark pixels have no reliable hue.
  cv::Mat bright;
  cv::inRange(hsv, cv::Scalar(0, 0, 40), cv::Scalar(180, 256, 256), bright);
  cv::Mat face = cv::Mat::zeros(rgb.size(), CV_8UC1);
  cv::ellipse(face, Scaled(outline, static_cast<float>(inner_fraction)), cv::Scalar(255), cv::FILLED);
  face &= bright;
  const cv::Mat skin = Histogram(hsv, face);
  if (skin.empty()) return;
  cv::Mat ring = cv::Mat::zeros(rgb.size(), CV_8UC1);
  cv::ellipse(ring, Scaled(outline, kRingOuter), cv::Scalar(255), cv::FILLED);
  cv::ellipse(ring, Scaled(outline, kRingInner), cv::Scalar(0), cv::FILLED);
  const cv::Mat around = Histogram(hsv, ring);
  hist_ = SaturatingOnFace(skin, hsv, face);
  // P(skin | colour) with even priors.
  against_surroundings_ = around.empty() ? hist_ : SaturatingOnFace(skin / (skin + around + 1e-4f), hsv, face);
}

void SkinModel::Reset() {
  hist_.release();
  against_surroundings_.release();
}

cv::Mat SkinModel::Likelihood(const cv::Mat& rgb) const { return BackProject(hist_, rgb); }

cv::Mat SkinModel::AgainstSurroundings(const cv::Mat& rgb) const { return BackProject(against_surroundings_, rgb); }

}  // namespace gazed::headpose
