#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "headpose/camera_motion.h"
#include "headpose/head_pose.h"

namespace gazed::headpose {

/// Options of LandmarkBaseline.
struct LandmarkBaselineOptions {
  /// dlib's 68-point shape predictor, not empty (the constructor finds out whether it loads).
  std::string model_path = "/usr/share/dlib/shape_predictor_68_face_landmarks.dat";
  std::optional<double> focal_px;              ///< px, > 0; default: the image width (53 deg across)
  std::optional<cv::Point2d> principal_point;  ///< px, finite; default: the image centre
  /// Frames between detector runs while tracking; 0 runs it only to (re)acquire a face. >= 0.
  int redetect_every = 30;
  /// Image doublings before detection: the detector finds faces of 80 px and up. [0, 4].
  int detect_upsample = 0;
  /// A redetection accepts weaker detections than an acquisition (dlib's score offset):
  /// the frontal detector's score falls as the head turns. Finite.
  double redetect_threshold = -0.5;
  /// RMS reprojection error of the generic face, as a fraction of the outer eye-corner
  /// distance, above which the fit is rejected and tracking lost; > 0.
  double max_reprojection_error = 0.1;
  /// Standard deviation of grey levels in the face box below which the fit is rejected and
  /// tracking lost: the shape predictor fits a face to a blank wall too, and a face has
  /// eyes, brows and a mouth. >= 0.
  double min_face_contrast = 8;

  /// True if every field is in range; else false naming each offending field, its value
  /// and its range in `error` (if not null).
  bool IsValid(std::string* error) const;
};

struct LandmarkPose {
  bool found = false;
  bool detected = false;  // the face detector found the face on this frame (re-initialised)
  EulerDeg euler;
  /// Nose tip of the generic face in the camera frame, metres (the face is average-sized,
  /// so this is the true position only up to the subject's scale).
  Eigen::Vector3d translation_m = Eigen::Vector3d::Zero();
  std::vector<cv::Point2f> landmarks;  // the 68 iBUG points, pixels; also when the fit was rejected
  cv::Rect face_box;                   // where the shape predictor ran
  /// 1 - RMS reprojection error / its maximum, in [0, 1]; 0 when not found.
  double confidence = 0;
};

/// Landmark head-pose tracker: dlib's HOG frontal face detector to acquire a face, dlib's
/// 68-point shape predictor in a box from the previous frame's landmarks while tracking,
/// cv::solvePnP on a generic 3D face for the pose. One face, one camera, not thread-safe.
class LandmarkBaseline {
 public:
  /// Loads the landmark model; std::runtime_error naming the path and the Debian package
  /// (libdlib-data) when it is missing or unreadable. @throws std::invalid_argument if
  /// !options.IsValid().
  explicit LandmarkBaseline(const LandmarkBaselineOptions& options = {});
  ~LandmarkBaseline();
  LandmarkBaseline(LandmarkBaseline&&) noexcept;
  LandmarkBaseline& operator=(LandmarkBaseline&&) noexcept;

  /// `rgb` is CV_8UC3; std::invalid_argument otherwise. `camera` carries the last frame's
  /// landmarks, where the next search starts, by the camera's own turn (camera_motion.h).
  LandmarkPose Track(const cv::Mat& rgb, const CameraMotion& camera = StillCamera());
  /// Forgets the tracked face: the next frame runs the detector.
  void Reset();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace gazed::headpose
