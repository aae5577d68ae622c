#pragma once

#include <deque>
#include <string>

#include <opencv2/core/mat.hpp>

namespace gazed::segmentation {

struct ApparentMotionOptions {
  int history_frames = 10;  ///< frames in each pixel's model (thesis: ten, a third of a second), [2, 100]
  /// Floor of a channel's standard deviation, grey levels, > 0: a pixel that never changed
  /// still has camera noise and compression.
  double min_sigma = 3.0;

  /// True if every field is in range; else false naming each offending field.
  bool IsValid(std::string* error) const;
};

/// The thesis' "apparent motion" (3.4): a Gaussian model of each pixel's (R, G, B) over the
/// last frames, and how far a new frame departs from it. The camera is held still while
/// it runs (the head fixates during a poke), so a stationary scene has a low variance and
/// the sudden motion of a struck object stands out. Not thread-safe.
class ApparentMotion {
 public:
  explicit ApparentMotion(const ApparentMotionOptions& options = {});

  /// How significant each pixel's change in `rgb` (CV_8UC3, the same size each call) is
  /// against the model of the frames before it: CV_32FC1, the largest over the channels of
  /// |value - mean| / max(sigma, min_sigma); all zero until two frames are in the model.
  /// Then `rgb` joins the model (the oldest frame leaves once it is full).
  /// @throws std::invalid_argument for an empty or non-CV_8UC3 image, or a change of size.
  cv::Mat Update(const cv::Mat& rgb);
  /// Forgets every frame (after the camera moved).
  void Reset();
  /// Frames in the model now.
  int frames() const { return static_cast<int>(frames_.size()); }

 private:
  void Check(const cv::Mat& rgb) const;
  cv::Mat Significance(const cv::Mat& frame) const;  // frame: CV_64FC3
  void Learn(const cv::Mat& frame);

  ApparentMotionOptions options_;
  std::deque<cv::Mat> frames_;  // CV_64FC3
  cv::Mat sum_, sum_sq_;        // CV_64FC3 over frames_
};

}  // namespace gazed::segmentation
