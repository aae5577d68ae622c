#include "headpose/frontal_detector.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "common/option_checks.h"
#include "common/units.h"

namespace gazed::headpose {
namespace {

const FrontalOptions& Checked(const FrontalOptions& options) {
  if (std::string error; !options.IsValid(&error)) throw std::invalid_argument("frontal detector options: " + error);
  return options;
}

}  // namespace

bool FrontalOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.Finite("min_symmetry", min_symmetry);
  check.AtLeast("max_bridge_offset", max_bridge_offset, 0);
  check.InRange("max_eye_tilt_deg", max_eye_tilt_deg, 0, 90);
  check.AtLeast("max_box_offset", max_box_offset, 0);
  return check.Done(error);  // cascade_path: empty or a file, which the detector loads
}

FrontalDetector::FrontalDetector(const FrontalOptions& options)
    : options_(Checked(options)), cascade_(options.cascade_path) {}

std::optional<cv::Rect> FrontalDetector::FindFace(const cv::Mat& face, int margin) {
  const int inner = face.cols - 2 * margin;
  std::optional<cv::Rect> box = cascade_.Find(face, inner * 2 / 5, {face.cols / 2.f, face.rows / 2.f});
  if (box) *box -= cv::Point(margin, margin);
  return box;
}

cv::Rect EyeBand(const cv::Size& patch, const std::optional<cv::Rect>& face_box) {
  if (!face_box) return {patch.width * 12 / 100, patch.height * 32 / 100, patch.width * 76 / 100, patch.height * 28 / 100};
  const cv::Rect& b = *face_box;
  // The cascade's eyes sit at about 0.38 of its box height.
  return cv::Rect(b.x + b.width / 20, b.y + b.height * 18 / 100, b.width * 9 / 10, b.height * 40 / 100) &
         cv::Rect(0, 0, patch.width, patch.height);
}

EyePair EyesFromFaceBox(const cv::Rect& box) {
  const float y = static_cast<float>(box.y + 0.356 * box.height);
  EyePair eyes;
  eyes.found = true;
  eyes.left = {static_cast<float>(box.x + 0.255 * box.width), y};
  eyes.right = {static_cast<float>(box.x + 0.743 * box.width), y};
  return eyes;
}

double MirrorSymmetry(const cv::Mat& face, const EyePair& eyes, int top, int bottom, int half) {
  // Level the eye line, then compare the left half with the mirrored right half.
  const cv::Point2f bridge = (eyes.left + eyes.right) * 0.5f;
  const double tilt = Deg(std::atan2(eyes.right.y - eyes.left.y, eyes.right.x - eyes.left.x));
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

FrontalResult FrontalDetector::Detect(const cv::Mat& face, const EyePair& eyes, const std::optional<cv::Rect>& face_box) {
  FrontalResult r;
  if (!eyes.found) return r;
  const double tilt = Deg(std::atan2(eyes.right.y - eyes.left.y, eyes.right.x - eyes.left.x));
  const double bridge_x = (eyes.left.x + eyes.right.x) / 2;
  r.bridge_offset = std::abs(bridge_x - face.cols / 2.0) / face.cols;
  const double eye_distance = eyes.right.x - eyes.left.x;
  const int eye_y = static_cast<int>((eyes.left.y + eyes.right.y) / 2);
  const int top = std::max(0, eye_y - static_cast<int>(0.3 * eye_distance));
  const int bottom = std::min(face.rows, eye_y + static_cast<int>(1.1 * eye_distance));
  r.symmetry = MirrorSymmetry(face, eyes, top, bottom, static_cast<int>(std::min({0.8 * eye_distance, bridge_x - 1, face.cols - bridge_x - 1})));
  const bool geometric = r.symmetry >= options_.min_symmetry && r.bridge_offset <= options_.max_bridge_offset &&
                         std::abs(tilt) <= options_.max_eye_tilt_deg;
  r.cascade_hit = cascade_.empty();
  if (face_box && !cascade_.empty()) {
    const cv::Rect& b = *face_box;
    r.box_offset = std::abs(b.x + b.width / 2.0 - face.cols / 2.0) / face.cols;
    r.cascade_hit = b.contains(cv::Point(eyes.left)) && b.contains(cv::Point(eyes.right)) &&
                    r.box_offset <= options_.max_box_offset;
  }
  r.frontal = geometric && r.cascade_hit;
  return r;
}

}  // namespace gazed::headpose
