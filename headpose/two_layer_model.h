#pragma once

#include <deque>
#include <string>

#include <opencv2/core.hpp>

#include "headpose/camera_motion.h"

namespace gazed::headpose {

/// Tuning of the two-layer body/background model (thesis 8.7.1).
struct TwoLayerOptions {
  int diff_threshold = 15;   ///< grey levels; |I_t - I_t-1| above this is motion; [0, 255]
  int min_blob_area = 250;   ///< px; smaller moving blobs get no body tracker; > 0
  int search_radius = 10;    ///< px the body template tracker searches each frame, >= 0
  int layer_margin = 3;      ///< grey levels one layer must beat the other by to take a pixel, [0, 255]
  int detect_span = 4;       ///< frames apart of the difference a body is first found in, > 0

  /// True if every field is in range; else false naming each offending field, its value
  /// and its range in `error` (if not null).
  bool IsValid(std::string* error) const;
};

/// Head detection by image differencing: a template tracker follows the largest moving
/// blob, and each pixel is assigned to whichever of two layers predicts it better, a
/// "body layer" moving with that tracker or a stationary "background layer". Pixels
/// that neither layer explains better keep their previous layer, which gives a cleaner,
/// more persistent body outline than raw differencing. Not thread-safe.
class TwoLayerModel {
 public:
  /// @throws std::invalid_argument if !options.IsValid().
  explicit TwoLayerModel(const TwoLayerOptions& options);

  /// Feeds one grey frame (CV_8UC1, same size every call until Reset()). `camera` is how
  /// the camera's turn moved the image since the last frame: the background layer and the
  /// body are carried by it, so only what moved in the world is motion.
  void Update(const cv::Mat& gray, const CameraMotion& camera = StillCamera());
  void Reset();

  /// True once a moving blob has been found and while its layer keeps some support.
  bool has_body() const { return has_body_; }
  /// Body layer, CV_8UC1 0/255, holes filled; all zero without a body.
  const cv::Mat& body_mask() const { return body_mask_; }
  /// Displacement of the body layer in the last frame, px.
  cv::Point body_motion() const { return motion_; }

 private:
  void FollowCamera(const cv::Mat& cur, const CameraMotion& camera);
  void StartBody(const cv::Mat& moving);
  void TrackBody(const cv::Mat& cur);
  void AssignLayers(const cv::Mat& cur);

  TwoLayerOptions options_;
  cv::Mat prev_;
  std::deque<cv::Mat> history_;  // the last detect_span frames while there is no body
  cv::Mat body_mask_;
  cv::Rect body_box_;
  bool has_body_ = false;
  cv::Point motion_{0, 0};
};

/// The largest 8-connected blob of `mask` with its holes filled (CV_8UC1 0/255).
cv::Mat LargestBlob(const cv::Mat& mask);

}  // namespace gazed::headpose
