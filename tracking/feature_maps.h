#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/objdetect.hpp>

namespace gazed::tracking {

// Low-level feature detectors of the attention system (thesis 8.4). Each takes an RGB
// CV_8UC3 image and returns a CV_32FC1 map of the same size, values in [0, 1].

/// Colour: saturation times brightness, so bright, vivid toys stand out of a dull room.
cv::Mat ColourMap(const cv::Mat& rgb);

/// Skin tone (thesis figure 8-4): 1 where (R, G, B) is consistent with skin: red dominant,
/// green above blue, neither too dark nor grey; 0 elsewhere.
cv::Mat SkinToneMap(const cv::Mat& rgb);

/// Motion by differencing successive frames. The robot's own eye motion shifts the whole
/// image; the previous frame is first moved by the shift the joint-angle change predicts,
/// so only things that moved in the world remain. Not thread-safe.
class MotionMap {
 public:
  /// `threshold` in grey levels: smaller differences are noise.
  explicit MotionMap(double threshold = 12) : threshold_(threshold) {}
  /// `predicted_shift_px`: where a point of the previous frame appears in this one, minus
  /// where it was. The first frame (or one of a new size) gives an empty (all 0) map.
  cv::Mat Update(const cv::Mat& rgb, const cv::Point2d& predicted_shift_px);

 private:
  double threshold_;
  cv::Mat previous_grey_;
};

/// Frontal faces by the Viola-Jones detector (OpenCV's Haar cascade). Not thread-safe.
class FaceDetector {
 public:
  /// @throws std::runtime_error naming the file if the cascade cannot be loaded.
  explicit FaceDetector(const std::string& cascade_path = kDefaultCascade);
  std::vector<cv::Rect> Detect(const cv::Mat& rgb);
  /// 1 inside every detected face, 0 elsewhere.
  cv::Mat Map(const cv::Mat& rgb);

  static constexpr const char* kDefaultCascade =
      "/usr/share/opencv4/haarcascades/haarcascade_frontalface_default.xml";

 private:
  cv::CascadeClassifier cascade_;
};

}  // namespace gazed::tracking
