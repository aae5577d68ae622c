#include "tracking/attention.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "common/option_checks.h"

namespace gazed::tracking {
namespace {

const AttentionOptions& Checked(const AttentionOptions& options) {
  if (std::string error; !options.IsValid(&error)) throw std::invalid_argument("attention options: " + error);
  return options;
}

}  // namespace

bool AttentionOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.Nested("camera", camera);
  check.AtLeast("persistence", persistence, 0);
  check.AtLeast("min_salience", min_salience, 0);
  check.AtLeast("blur_px", blur_px, 0);
  check.Require(surround_px >= 1 && surround_px % 2 == 1, "surround_px", surround_px, "odd and >= 1");
  check.AtLeast("border_px", border_px, 0);
  check.AtLeast("follow_radius_px", follow_radius_px, 0);
  check.Nested("habituation", habituation);
  return check.Done(error);
}

Attention::Attention(const Options& options) : options_(Checked(options)), habituation_(options.habituation) {}

const cv::Mat& Attention::BorderTaper(const cv::Size& size) {
  if (taper_.size() == size) return taper_;
  taper_.create(size, CV_32F);
  const float band = static_cast<float>(std::max(options_.border_px, 1));
  for (int r = 0; r < size.height; ++r) {
    for (int c = 0; c < size.width; ++c) {
      const int edge = std::min({r, c, size.height - 1 - r, size.width - 1 - c});
      taper_.at<float>(r, c) = options_.border_px > 0 ? std::min(1.f, static_cast<float>(edge) / band) : 1.f;
    }
  }
  return taper_;
}

AttentionResult Attention::Update(const cv::Mat& rgb, const Eigen::Matrix3d& ego_motion,
                                  const Eigen::Isometry3d& X_TorsoEye, double dt_s, const cv::Point2d* attended) {
  const Pinhole& camera = options_.camera;
  cv::Mat colour = ColourMap(rgb), surround;
  const int s = options_.surround_px | 1;
  cv::blur(colour, surround, cv::Size(s, s), cv::Point(-1, -1), cv::BORDER_REPLICATE);
  cv::Mat map = weights_.colour * cv::max(colour - surround, 0);
  const cv::Mat motion = motion_.Update(rgb, ego_motion);
  if (weights_.motion > 0) map += weights_.motion * motion;
  if (weights_.skin > 0) map += weights_.skin * SkinToneMap(rgb);
  std::vector<cv::Rect> faces;
  if (weights_.face > 0) {
    faces = faces_.Detect(rgb);
    map += weights_.face * FaceDetector::Map(faces, rgb.size());
  }
  const int k = options_.blur_px | 1;
  cv::GaussianBlur(map, map, cv::Size(k, k), 0);
  habituation_.Update(dt_s, PixelToDirection(camera, X_TorsoEye, camera.centre()));
  if (weights_.habituation > 0) map -= weights_.habituation * habituation_.Map(camera, X_TorsoEye);
  map = cv::max(map, 0);
  cv::multiply(map, BorderTaper(map.size()), map);

  AttentionResult result;
  double peak_value;
  cv::Point peak;
  cv::minMaxLoc(map, nullptr, &peak_value, nullptr, &peak);
  result.peak = peak;
  result.peak_salience = static_cast<float>(peak_value);

  // The locus moves with the eye's own motion, then to its blob's local maximum (or stays
  // on what gaze rests on).
  const Eigen::Vector2d carried = Apply(ego_motion, Eigen::Vector2d(locus_.x, locus_.y));
  const cv::Point2d moved = attended != nullptr ? *attended : cv::Point2d(carried.x(), carried.y());
  const cv::Rect bounds(0, 0, map.cols, map.rows);
  if ((has_locus_ || attended != nullptr) && bounds.contains(moved)) {
    double local_value = map.at<float>(static_cast<int>(moved.y), static_cast<int>(moved.x));
    locus_ = moved;
    if (attended == nullptr) {
      const int r = static_cast<int>(options_.follow_radius_px);
      const cv::Rect window = cv::Rect(static_cast<int>(moved.x) - r, static_cast<int>(moved.y) - r, 2 * r + 1, 2 * r + 1) & bounds;
      cv::Point local;
      cv::minMaxLoc(map(window), nullptr, &local_value, nullptr, &local);
      locus_ = cv::Point2d(local + window.tl());
    }
    has_locus_ = true;
    result.locus_salience = static_cast<float>(local_value);
    if (peak_value > (1 + options_.persistence) * local_value && peak_value >= options_.min_salience) {
      locus_ = result.peak;
      result.locus_salience = result.peak_salience;
      result.switched = true;
    }
  } else if (peak_value >= options_.min_salience) {
    locus_ = result.peak;
    result.locus_salience = result.peak_salience;
    result.switched = true;
    has_locus_ = true;
  }
  result.locus = locus_;
  result.salient = has_locus_ && result.locus_salience >= options_.min_salience;
  result.map = map;
  result.faces = std::move(faces);
  return result;
}

}  // namespace gazed::tracking
