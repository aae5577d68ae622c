#include "tracking/feature_maps.h"

#include <algorithm>
#include <stdexcept>

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

namespace gazed::tracking {

cv::Mat ColourMap(const cv::Mat& rgb) {
  cv::Mat hsv;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  cv::Mat channels[3];
  cv::split(hsv, channels);
  cv::Mat saturation, value, map;
  channels[1].convertTo(saturation, CV_32F, 1.0 / 255);
  channels[2].convertTo(value, CV_32F, 1.0 / 255);
  cv::multiply(saturation, value, map);
  return map;
}

cv::Mat SkinToneMap(const cv::Mat& rgb) {
  cv::Mat map(rgb.size(), CV_32F);
  for (int r = 0; r < rgb.rows; ++r) {
    const cv::Vec3b* in = rgb.ptr<cv::Vec3b>(r);
    float* out = map.ptr<float>(r);
    for (int c = 0; c < rgb.cols; ++c) {
      const int R = in[c][0], G = in[c][1], B = in[c][2];
      const int spread = std::max({R, G, B}) - std::min({R, G, B});
      out[c] = R > 95 && G > 40 && B > 20 && spread > 15 && R - G > 15 && G > B ? 1.f : 0.f;
    }
  }
  return map;
}

cv::Mat MotionMap::Update(const cv::Mat& rgb, const Eigen::Matrix3d& ego_motion) {
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  cv::Mat map = cv::Mat::zeros(rgb.size(), CV_32F);
  const Eigen::Vector3d centre((grey.cols - 1) / 2.0, (grey.rows - 1) / 2.0, 1);
  const double ego_shift = ((ego_motion * centre).hnormalized() - centre.head<2>()).norm();
  if (!previous_grey_.empty() && previous_grey_.size() == grey.size() && ego_shift <= max_ego_shift_px_) {
    cv::Matx33d H;
    for (int r = 0; r < 3; ++r) {
      for (int c = 0; c < 3; ++c) H(r, c) = ego_motion(r, c);
    }
    cv::Mat moved, valid, difference;
    cv::warpPerspective(previous_grey_, moved, H, grey.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, 0);
    // Pixels brought in from outside the previous frame say nothing about motion.
    cv::warpPerspective(cv::Mat(grey.size(), CV_8U, 255), valid, H, grey.size(), cv::INTER_NEAREST);
    cv::absdiff(grey, moved, difference);
    cv::Mat moving = (difference > threshold_) & (valid == 255);
    moving.convertTo(map, CV_32F, 1.0 / 255);
  }
  previous_grey_ = grey;
  return map;
}

FaceDetector::FaceDetector(const std::string& cascade_path) {
  if (!cascade_.load(cascade_path)) {
    throw std::runtime_error("cannot load the face cascade '" + cascade_path +
                             "' (Debian: apt-get install opencv-data)");
  }
}

std::vector<cv::Rect> FaceDetector::Detect(const cv::Mat& rgb) {
  return DetectMagnified(rgb, cv::Rect(0, 0, rgb.cols, rgb.rows), 1);
}

std::vector<cv::Rect> FaceDetector::DetectMagnified(const cv::Mat& rgb, const cv::Rect& window, int magnify) {
  constexpr int kMinFacePx = 20;
  const cv::Rect inside = window & cv::Rect(0, 0, rgb.cols, rgb.rows);
  if (inside.empty()) return {};
  cv::Mat grey;
  cv::cvtColor(rgb(inside), grey, cv::COLOR_RGB2GRAY);
  // No histogram equalization: on a plain wall it saturates a small face out of recognition.
  if (magnify > 1) cv::resize(grey, grey, cv::Size(), magnify, magnify, cv::INTER_LINEAR);
  std::vector<cv::Rect> found;
  cascade_.detectMultiScale(grey, found, magnify > 1 ? 1.1 : 1.2, 3, 0, cv::Size(kMinFacePx, kMinFacePx) * magnify);
  std::vector<cv::Rect> faces;
  for (const cv::Rect& f : found) {
    faces.emplace_back(inside.x + f.x / magnify, inside.y + f.y / magnify, f.width / magnify, f.height / magnify);
  }
  return faces;
}

cv::Mat FaceDetector::Map(const std::vector<cv::Rect>& faces, const cv::Size& size) {
  cv::Mat map = cv::Mat::zeros(size, CV_32F);
  for (const cv::Rect& face : faces) map(face & cv::Rect(0, 0, map.cols, map.rows)).setTo(1);
  return map;
}

}  // namespace gazed::tracking
