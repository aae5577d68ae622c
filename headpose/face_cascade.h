#pragma once

#include <optional>
#include <string>

#include <opencv2/core.hpp>
#include <opencv2/objdetect.hpp>

namespace gazed::headpose {

/// OpenCV's Viola-Jones frontal face cascade, the support the issue allows for head
/// detection and the frontal test. An empty path gives a cascade that finds nothing.
/// Not thread-safe (the cascade keeps scratch state).
class FaceCascade {
 public:
  /// @throws std::invalid_argument if a path is given and does not load.
  explicit FaceCascade(const std::string& path);

  bool empty() const { return cascade_.empty(); }
  /// The face (CV_8UC1 `gray`) of side at least `min_side` px whose centre is nearest `near`.
  std::optional<cv::Rect> Find(const cv::Mat& gray, int min_side, const cv::Point2f& near);

 private:
  cv::CascadeClassifier cascade_;
};

/// Head outline width per cascade box width (measured on the rendered heads: the box
/// spans the cheeks, brows to mouth, and is centred on the outline).
inline constexpr float kOutlinePerBox = 1.1f;

/// The upright head outline a frontal face box sits in.
cv::RotatedRect OutlineFromFaceBox(const cv::Rect& box);

}  // namespace gazed::headpose
