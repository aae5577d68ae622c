#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>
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

/// Motion by differencing successive frames. The robot's own eye motion moves the whole
/// image; the previous frame is first warped by the motion the joint-angle change
/// predicts (EgoMotion), so only things that moved in the world remain. Not thread-safe.
class MotionMap {
 public:
  /// `threshold` in grey levels: smaller differences are noise. Frames whose ego-motion
  /// moves the image centre more than `max_ego_shift_px` give an empty map: the eyes'
  /// translation then adds parallax the rotation cannot predict (saccadic suppression).
  explicit MotionMap(double threshold = 12, double max_ego_shift_px = 4)
      : threshold_(threshold), max_ego_shift_px_(max_ego_shift_px) {}
  /// `ego_motion`: homography from pixels of the previous frame to this one. The first
  /// frame (or one of a new size) gives an empty (all 0) map.
  cv::Mat Update(const cv::Mat& rgb, const Eigen::Matrix3d& ego_motion);

 private:
  double threshold_, max_ego_shift_px_;
  cv::Mat previous_grey_;
};

/// Frontal faces by the Viola-Jones detector (OpenCV's Haar cascade). Not thread-safe.
class FaceDetector {
 public:
  /// @throws std::runtime_error naming the file if the cascade cannot be loaded.
  explicit FaceDetector(const std::string& cascade_path = kDefaultCascade);
  /// Faces in `rgb`, in image pixels.
  std::vector<cv::Rect> Detect(const cv::Mat& rgb);
  /// Faces in `window` of `rgb` magnified `magnify` times, in image pixels: a foveal look,
  /// as Cog's narrow-field cameras gave. A face across a table is ~25 px wide in a 320x240
  /// eye, at the cascade's limit (thesis 8.3: too distant to be imaged well).
  std::vector<cv::Rect> DetectMagnified(const cv::Mat& rgb, const cv::Rect& window, int magnify);
  /// 1 inside every face of `faces`, 0 elsewhere, in an image of `size`.
  static cv::Mat Map(const std::vector<cv::Rect>& faces, const cv::Size& size);

  static constexpr const char* kDefaultCascade =
      "/usr/share/opencv4/haarcascades/haarcascade_frontalface_default.xml";

 private:
  cv::CascadeClassifier cascade_;
};

}  // namespace gazed::tracking
