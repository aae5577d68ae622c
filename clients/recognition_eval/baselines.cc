#include "clients/recognition_eval/baselines.h"

#include <algorithm>
#include <cmath>

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

namespace gazed::recognition_eval {
namespace {

constexpr int kHueBins = 30, kSaturationBins = 16;

cv::Mat HueSaturation(const cv::Mat& rgb, const cv::Mat& mask) {
  cv::Mat hsv, histogram;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  const int channels[] = {0, 1}, sizes[] = {kHueBins, kSaturationBins};
  const float hue[] = {0, 180}, saturation[] = {0, 256};
  const float* ranges[] = {hue, saturation};
  cv::calcHist(&hsv, 1, channels, mask, histogram, 2, sizes, ranges);
  return histogram;
}

cv::Point2f Centroid(const cv::Mat& mask) {
  const cv::Moments m = cv::moments(mask, true);
  return m.m00 > 0 ? cv::Point2f(static_cast<float>(m.m10 / m.m00), static_cast<float>(m.m01 / m.m00)) : cv::Point2f(-1, -1);
}

}  // namespace

void ColourHistogramBaseline::AddView(int object, const cv::Mat& rgb, const cv::Mat& mask) {
  if (object >= static_cast<int>(models_.size())) models_.resize(static_cast<size_t>(object) + 1);
  Model& m = models_[static_cast<size_t>(object)];
  const cv::Mat h = HueSaturation(rgb, mask);
  m.histogram = m.histogram.empty() ? h : m.histogram + h;
  m.area_px += (cv::countNonZero(mask) - m.area_px) / ++m.views;
}

Guess ColourHistogramBaseline::Find(const cv::Mat& rgb) const {
  const cv::Mat image = HueSaturation(rgb, cv::Mat());
  cv::Mat hsv;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  Guess best;
  for (size_t object = 0; object < models_.size(); ++object) {
    const Model& m = models_[object];
    if (m.views == 0) continue;
    // R = min(M / I, 1) (Swain and Ballard), M the merged views scaled to one.
    cv::Mat ratio = m.histogram * (m.area_px / cv::sum(m.histogram)[0]);  // one view's worth of pixels
    ratio = cv::min(ratio / cv::max(image, 1.0), 1.0);
    cv::Mat back(rgb.size(), CV_32FC1);
    for (int y = 0; y < rgb.rows; ++y) {
      for (int x = 0; x < rgb.cols; ++x) {
        const cv::Vec3b p = hsv.at<cv::Vec3b>(y, x);
        back.at<float>(y, x) = ratio.at<float>(p[0] * kHueBins / 180, p[1] * kSaturationBins / 256);
      }
    }
    const int side = std::max(3, static_cast<int>(std::sqrt(m.area_px)) | 1);  // the object's size
    cv::blur(back, back, {side, side});
    double peak = 0;
    cv::Point at;
    cv::minMaxLoc(back, nullptr, &peak, nullptr, &at);
    if (peak > best.score) best = {static_cast<int>(object), cv::Point2f(at), peak};
  }
  return best;
}

// Small patches: the objects are 30 to 60 px across at 320x240, ORB's default 31 px patch
// leaves few keypoints on them.
FeatureBaseline FeatureBaseline::Orb() {
  return {cv::ORB::create(500, 1.2f, 4, 15, 0, 2, cv::ORB::HARRIS_SCORE, 15, 10), cv::NORM_HAMMING};
}

// OpenCV's defaults (Lowe's): the first octave doubles the image, which suits small objects.
FeatureBaseline FeatureBaseline::Sift() { return {cv::SIFT::create(), cv::NORM_L2}; }

void FeatureBaseline::AddView(int object, const cv::Mat& rgb, const cv::Mat& mask) {
  Model m{object, {}, {}, Centroid(mask)};
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  features_->detectAndCompute(grey, mask, m.keypoints, m.descriptors);
  if (m.keypoints.size() >= 3) models_.push_back(std::move(m));
}

Guess FeatureBaseline::Find(const cv::Mat& rgb) const {
  cv::Mat grey, descriptors;
  std::vector<cv::KeyPoint> keypoints;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  features_->detectAndCompute(grey, cv::Mat(), keypoints, descriptors);
  Guess best;
  if (keypoints.size() < 3) return best;
  const cv::BFMatcher matcher(norm_);
  for (const Model& m : models_) {
    std::vector<std::vector<cv::DMatch>> knn;
    matcher.knnMatch(m.descriptors, descriptors, knn, 2);
    std::vector<cv::Point2f> from, to;
    for (const std::vector<cv::DMatch>& k : knn) {
      if (k.size() == 2 && k[0].distance < 0.8f * k[1].distance) {
        from.push_back(m.keypoints[static_cast<size_t>(k[0].queryIdx)].pt);
        to.push_back(keypoints[static_cast<size_t>(k[0].trainIdx)].pt);
      }
    }
    if (from.size() < 3) continue;
    std::vector<uint8_t> inliers;
    const cv::Mat transform = cv::estimateAffinePartial2D(from, to, inliers, cv::RANSAC, 4.0);
    if (transform.empty()) continue;
    const double count = cv::countNonZero(inliers);
    if (count <= best.score) continue;
    const cv::Matx23d t = transform;
    best = {m.object, cv::Point2f(static_cast<float>(t(0, 0) * m.centre.x + t(0, 1) * m.centre.y + t(0, 2)),
                                  static_cast<float>(t(1, 0) * m.centre.x + t(1, 1) * m.centre.y + t(1, 2))), count};
  }
  return best;
}

}  // namespace gazed::recognition_eval
