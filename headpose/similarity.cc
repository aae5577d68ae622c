#include "headpose/similarity.h"

#include <cmath>

#include <opencv2/calib3d.hpp>

namespace gazed::headpose {

cv::Point2d Similarity::Apply(const cv::Point2d& p) const {
  const double c = scale * std::cos(theta);
  const double s = scale * std::sin(theta);
  return {c * p.x - s * p.y + t.x, s * p.x + c * p.y + t.y};
}

Similarity Similarity::Inverse() const {
  Similarity inv{1.0 / scale, -theta, {0, 0}};
  const cv::Point2d mt = inv.Apply(t);
  inv.t = -mt;
  return inv;
}

Similarity Similarity::After(const Similarity& first) const {
  Similarity out{scale * first.scale, theta + first.theta, {0, 0}};
  out.t = Apply(first.t);
  return out;
}

Similarity Similarity::Toward(const Similarity& to, double gain) const {
  const double turn = std::remainder(to.theta - theta, 2 * CV_PI);
  return {scale * std::pow(to.scale / scale, gain), theta + gain * turn, t + gain * (to.t - t)};
}

std::optional<Similarity> FitSimilarity(const std::vector<cv::Point2f>& from, const std::vector<cv::Point2f>& to,
                                        double inlier_px, std::vector<unsigned char>* inliers) {
  if (from.size() < 3 || from.size() != to.size()) return std::nullopt;
  std::vector<unsigned char> flags;
  const cv::Mat a = cv::estimateAffinePartial2D(from, to, flags, cv::RANSAC, inlier_px, 500, 0.995, 10);
  if (a.empty()) return std::nullopt;
  if (inliers) *inliers = flags;
  const double c = a.at<double>(0, 0);
  const double s = a.at<double>(1, 0);
  return Similarity{std::hypot(c, s), std::atan2(s, c), {a.at<double>(0, 2), a.at<double>(1, 2)}};
}

}  // namespace gazed::headpose
