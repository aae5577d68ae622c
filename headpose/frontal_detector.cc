#include "frontal_detector.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace gazed::headpose {

FrontalDetector::FrontalDetector(const FrontalParams& params) : params_(params) {
  if (!params_.cascade_path.empty() && !cascade_.load(params_.cascade_path))
    throw std::invalid_argument("FrontalDetector: cannot load the cascade '" + params_.cascade_path +
                                "' (install opencv-data, or leave cascade_path empty for symmetry only)");
}

double MirrorSymmetry(const cv::Mat& face, const EyePair& eyes, int top, int bottom, int half) {
  // Level the eye line, then compare the left half with the mirrored right half.
  const cv::Point2f bridge = (eyes.left + eyes.right) * 0.5f;
  const double tilt = std::atan2(eyes.right.y - eyes.left.y, eyes.right.x - eyes.left.x) * 180 / CV_PI;
  // Smoothed, so that the features count and skin texture does not.
  cv::Mat smooth, level;
  cv::GaussianBlur(face, smooth, cv::Size(0, 0), 1.5);
  cv::warpAffine(smooth, level, cv::getRotationMatrix2D(bridge, tilt, 1.0), face.size(), cv::INTER_LINEAR,
                 cv::BORDER_REPLICATE);
  const int x0 = static_cast<int>(std::lround(bridge.x)) - half;
  const cv::Rect left(x0, top, half, bottom - top);
  const cv::Rect right(x0 + half, top, half, bottom - top);
  const cv::Rect all(0, 0, face.cols, face.rows);
  if ((left & all) != left || (right & all) != right || left.area() < 16) return -1;
  cv::Mat mirrored, score;
  cv::flip(level(right), mirrored, 1);
  cv::matchTemplate(level(left), mirrored, score, cv::TM_CCOEFF_NORMED);
  return score.at<float>(0, 0);
}

FrontalResult FrontalDetector::Detect(const cv::Mat& face, const EyePair& eyes) {
  FrontalResult r;
  if (!eyes.found) return r;
  const double tilt = std::atan2(eyes.right.y - eyes.left.y, eyes.right.x - eyes.left.x) * 180 / CV_PI;
  const double bridge_x = (eyes.left.x + eyes.right.x) / 2;
  r.bridge_offset = std::abs(bridge_x - face.cols / 2.0) / face.cols;
  const double eye_distance = eyes.right.x - eyes.left.x;
  const int eye_y = static_cast<int>((eyes.left.y + eyes.right.y) / 2);
  const int top = std::max(0, eye_y - static_cast<int>(0.3 * eye_distance));
  const int bottom = std::min(face.rows, eye_y + static_cast<int>(1.1 * eye_distance));
  r.symmetry = MirrorSymmetry(face, eyes, top, bottom, static_cast<int>(std::min({0.8 * eye_distance, bridge_x - 1, face.cols - bridge_x - 1})));
  r.cascade_hit = cascade_.empty();
  const bool geometric = r.symmetry >= params_.min_symmetry && r.bridge_offset <= params_.max_bridge_offset &&
                         std::abs(tilt) <= params_.max_eye_tilt_deg;
  if (geometric && !cascade_.empty()) {
    std::vector<cv::Rect> faces;
    cascade_.detectMultiScale(face, faces, 1.1, 2, 0, cv::Size(face.cols / 2, face.cols / 2));
    r.cascade_hit = !faces.empty();
  }
  r.frontal = geometric && r.cascade_hit;
  return r;
}

}  // namespace gazed::headpose
