#include "headpose/baseline/landmark_baseline.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include <dlib/image_processing.h>
#include <dlib/image_processing/frontal_face_detector.h>
#include <dlib/opencv.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "common/option_checks.h"
#include "headpose/baseline/generic_face.h"

namespace gazed::headpose {
namespace {

constexpr size_t kLandmarkCount = 68;

std::string MissingModelMessage(const std::string& path, const std::string& why) {
  return "landmark model " + path + ": " + why +
         " (dlib's 68-point model comes with the Debian package libdlib-data: apt-get install libdlib-data)";
}

dlib::shape_predictor LoadPredictor(const std::string& path) {
  if (!std::filesystem::is_regular_file(path)) throw std::runtime_error(MissingModelMessage(path, "not found"));
  dlib::shape_predictor predictor;
  try {
    dlib::deserialize(path) >> predictor;
  } catch (const std::exception& e) {
    throw std::runtime_error(MissingModelMessage(path, std::string("unreadable: ") + e.what()));
  }
  if (predictor.num_parts() != kLandmarkCount) {
    throw std::runtime_error(MissingModelMessage(path, "has " + std::to_string(predictor.num_parts()) +
                                                           " landmarks, not 68"));
  }
  return predictor;
}

// Square box of side sqrt(area) of the landmarks' bounding box, centred on it: a size
// that changes less with yaw and roll than the width or the height.
struct LandmarkFrame {
  cv::Point2d centre;
  double size;
};

LandmarkFrame FrameOf(const std::vector<cv::Point2f>& landmarks) {
  const cv::Rect box = cv::boundingRect(landmarks);
  return {(box.tl() + box.br()) * 0.5, std::sqrt(std::max(1.0, box.area() * 1.0))};
}

double Overlap(const dlib::rectangle& a, const dlib::rectangle& b) {
  const double both = static_cast<double>(a.intersect(b).area());
  return both / static_cast<double>(a.area() + b.area() - both);
}

}  // namespace

struct LandmarkBaseline::Impl {
  explicit Impl(const LandmarkBaselineOptions& p) : options(p), predictor(LoadPredictor(p.model_path)) {}

  std::optional<dlib::rectangle> Detect(const cv::Mat& gray, const std::optional<dlib::rectangle>& near) {
    const double scale = std::ldexp(1.0, options.detect_upsample);
    cv::Mat scaled = gray;
    if (options.detect_upsample > 0) cv::resize(gray, scaled, {}, scale, scale, cv::INTER_LINEAR);
    std::vector<dlib::rect_detection> detections;
    detector(dlib::cv_image<unsigned char>(scaled), detections, near ? options.redetect_threshold : 0.0);
    // Acquiring: the strongest face. Tracking: the detection that overlaps the tracked face most.
    std::optional<dlib::rectangle> best;
    double best_score = near ? 0.0 : -std::numeric_limits<double>::infinity();
    for (const dlib::rect_detection& d : detections) {
      const dlib::rectangle r(std::lround(d.rect.left() / scale), std::lround(d.rect.top() / scale),
                              std::lround(d.rect.right() / scale), std::lround(d.rect.bottom() / scale));
      const double score = near ? Overlap(r, *near) : d.detection_confidence;
      if (score > best_score) {
        best = r;
        best_score = score;
      }
    }
    return best;
  }

  dlib::rectangle BoxFromLandmarks(const std::vector<cv::Point2f>& landmarks) const {
    const LandmarkFrame f = FrameOf(landmarks);
    const double side = box_scale * f.size;
    const cv::Point2d c = f.centre + box_offset * f.size;
    return dlib::centered_rect(dlib::point(std::lround(c.x), std::lround(c.y)), static_cast<unsigned long>(side),
                               static_cast<unsigned long>(side));
  }

  // Where the detector puts its box relative to the landmarks, so tracked boxes look
  // like the detections the shape predictor was trained on.
  void LearnBox(const dlib::rectangle& detection, const std::vector<cv::Point2f>& landmarks) {
    const LandmarkFrame f = FrameOf(landmarks);
    const dlib::dpoint c = dlib::dcenter(detection);
    box_offset = (cv::Point2d(c.x(), c.y()) - f.centre) / f.size;
    box_scale = std::sqrt(static_cast<double>(detection.area())) / f.size;
  }

  // Fits the generic face; returns the RMS reprojection error in pixels.
  double FitPose(const std::vector<cv::Point2f>& landmarks, const cv::Size& image_size, bool from_previous) {
    const double f = options.focal_px.value_or(image_size.width);
    // Pixel centres run 0..w-1, so the centre is at (w-1)/2 (a mirrored image mirrors the pose).
    const cv::Point2d c = options.principal_point.value_or(
        cv::Point2d((image_size.width - 1) * 0.5, (image_size.height - 1) * 0.5));
    const cv::Matx33d camera(f, 0, c.x, 0, f, c.y, 0, 0, 1);
    std::vector<cv::Point3d> model;
    std::vector<cv::Point2d> image;
    for (const GenericFacePoint& g : kGenericFace) {
      model.emplace_back(g.x, g.y, g.z);
      image.emplace_back(landmarks[static_cast<size_t>(g.landmark)]);
    }
    if (!from_previous) {
      // Start frontal, at the distance the eye-corner spacing implies.
      const double eyes_px = cv::norm(landmarks[kLeftEyeOuter] - landmarks[kRightEyeOuter]);
      const double z = f * kEyeOuterDistanceMm / std::max(1.0, eyes_px);
      const cv::Point2d nose = landmarks[kNoseTip];
      rvec = cv::Vec3d(0, 0, 0);
      tvec = cv::Vec3d((nose.x - c.x) * z / f, (nose.y - c.y) * z / f, z);
    }
    cv::solvePnP(model, image, camera, cv::noArray(), rvec, tvec, true, cv::SOLVEPNP_ITERATIVE);
    std::vector<cv::Point2d> projected;
    cv::projectPoints(model, rvec, tvec, camera, cv::noArray(), projected);
    double squares = 0;
    for (size_t i = 0; i < image.size(); ++i) squares += std::pow(cv::norm(projected[i] - image[i]), 2);
    return std::sqrt(squares / static_cast<double>(image.size()));
  }

  LandmarkBaselineOptions options;
  dlib::frontal_face_detector detector = dlib::get_frontal_face_detector();
  dlib::shape_predictor predictor;
  bool tracking = false;
  int frames_since_detection = 0;
  std::vector<cv::Point2f> previous_landmarks;
  cv::Point2d box_offset;
  double box_scale = 1;
  cv::Vec3d rvec;
  cv::Vec3d tvec;
};

bool LandmarkBaselineOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.Require(!model_path.empty(), "model_path", "''", "a file");
  if (focal_px) check.Positive("focal_px", *focal_px);
  if (principal_point) check.FiniteAll("principal_point", {principal_point->x, principal_point->y});
  check.AtLeast("redetect_every", redetect_every, 0);
  check.InRange("detect_upsample", detect_upsample, 0, 4);
  check.Finite("redetect_threshold", redetect_threshold);
  check.Positive("max_reprojection_error", max_reprojection_error);
  check.AtLeast("min_face_contrast", min_face_contrast, 0.0);
  return check.Done(error);
}

LandmarkBaseline::LandmarkBaseline(const LandmarkBaselineOptions& options) {
  if (std::string error; !options.IsValid(&error)) throw std::invalid_argument("landmark baseline options: " + error);
  impl_ = std::make_unique<Impl>(options);
}
LandmarkBaseline::~LandmarkBaseline() = default;
LandmarkBaseline::LandmarkBaseline(LandmarkBaseline&&) noexcept = default;
LandmarkBaseline& LandmarkBaseline::operator=(LandmarkBaseline&&) noexcept = default;

void LandmarkBaseline::Reset() {
  impl_->tracking = false;
  impl_->previous_landmarks.clear();
}

LandmarkPose LandmarkBaseline::Track(const cv::Mat& rgb, const CameraMotion& camera) {
  if (rgb.empty() || rgb.type() != CV_8UC3) {
    throw std::invalid_argument("LandmarkBaseline::Track: needs a non-empty 8-bit RGB image (CV_8UC3)");
  }
  Impl& s = *impl_;
  cv::Mat gray;
  cv::cvtColor(rgb, gray, cv::COLOR_RGB2GRAY);

  std::optional<dlib::rectangle> box;
  for (cv::Point2f& p : s.previous_landmarks) p = Moved(camera, p);
  if (s.tracking) box = s.BoxFromLandmarks(s.previous_landmarks);
  LandmarkPose pose;
  if (!s.tracking || (s.options.redetect_every > 0 && ++s.frames_since_detection >= s.options.redetect_every)) {
    box = s.Detect(gray, box);
    pose.detected = box.has_value();
    s.frames_since_detection = 0;
  }
  if (!box) {
    Reset();
    return pose;
  }

  const dlib::full_object_detection shape = s.predictor(dlib::cv_image<unsigned char>(gray), *box);
  for (unsigned long i = 0; i < shape.num_parts(); ++i) {
    pose.landmarks.emplace_back(static_cast<float>(shape.part(i).x()), static_cast<float>(shape.part(i).y()));
  }
  pose.face_box = cv::Rect(static_cast<int>(box->left()), static_cast<int>(box->top()),
                           static_cast<int>(box->width()), static_cast<int>(box->height()));
  if (pose.detected) s.LearnBox(*box, pose.landmarks);
  const cv::Rect inside = pose.face_box & cv::Rect(cv::Point(), gray.size());
  cv::Scalar mean, deviation;
  if (!inside.empty()) cv::meanStdDev(gray(inside), mean, deviation);
  if (inside.empty() || deviation[0] < s.options.min_face_contrast) {
    Reset();
    return pose;
  }

  const double rms = s.FitPose(pose.landmarks, gray.size(), s.tracking);
  const double eyes_px = cv::norm(pose.landmarks[kLeftEyeOuter] - pose.landmarks[kRightEyeOuter]);
  const double error = rms / std::max(1.0, eyes_px) / s.options.max_reprojection_error;
  const cv::Point2d centre = FrameOf(pose.landmarks).centre;
  if (error >= 1 || s.tvec[2] <= 0 || !cv::Rect(cv::Point(), gray.size()).contains(centre)) {
    Reset();
    return pose;
  }

  cv::Matx33d r;
  cv::Rodrigues(s.rvec, r);
  Eigen::Matrix3d rotation;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) rotation(i, j) = r(i, j);
  }
  pose.found = true;
  pose.euler = EulerFromRotation(rotation);
  pose.translation_m = Eigen::Vector3d(s.tvec[0], s.tvec[1], s.tvec[2]) / 1000.0;
  pose.confidence = 1 - error;
  s.tracking = true;
  s.previous_landmarks = pose.landmarks;
  return pose;
}

}  // namespace gazed::headpose
