#include "headpose/camera_motion.h"

#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace gazed::headpose {

cv::Point2f Moved(const CameraMotion& motion, const cv::Point2f& p) {
  const cv::Vec3d q = motion * cv::Vec3d(p.x, p.y, 1);
  return {static_cast<float>(q[0] / q[2]), static_cast<float>(q[1] / q[2])};
}

bool IsStill(const CameraMotion& motion, const cv::Size& size, double tolerance_px) {
  const float w = static_cast<float>(size.width), h = static_cast<float>(size.height);
  for (const cv::Point2f& corner : {cv::Point2f(0, 0), cv::Point2f(w, 0), cv::Point2f(0, h), cv::Point2f(w, h)}) {
    const cv::Point2f d = Moved(motion, corner) - corner;
    if (std::hypot(d.x, d.y) > tolerance_px) return false;
  }
  return true;
}

cv::Mat WarpOnto(const cv::Mat& before, const cv::Mat& now, const CameraMotion& motion) {
  if (before.size() != now.size() || before.type() != now.type()) {
    throw std::invalid_argument("WarpOnto: the two frames must have one size and type");
  }
  cv::Mat out = now.clone();
  cv::warpPerspective(before, out, cv::Mat(motion), now.size(), cv::INTER_LINEAR, cv::BORDER_TRANSPARENT);
  return out;
}

cv::Mat WarpMask(const cv::Mat& mask, const CameraMotion& motion) {
  cv::Mat out;
  cv::warpPerspective(mask, out, cv::Mat(motion), mask.size(), cv::INTER_NEAREST, cv::BORDER_CONSTANT, cv::Scalar(0));
  return out;
}

}  // namespace gazed::headpose
