#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "tracking/feature_maps.h"
#include "tracking/gaze_geometry.h"
#include "tracking/habituation.h"

namespace gazed::tracking {

/// Weights of the feature maps in the attention map (thesis 8.4: behavioural modulation
/// changes them at run time). Each >= 0; 0 switches a feature off (a face weight of 0
/// also skips the detector).
struct AttentionWeights {
  float colour = 1, motion = 1, skin = 0.3f, face = 1;
  float habituation = 1;  ///< how much habituation subtracts
};

/// One frame's attention (figure 8-7, bottom row).
struct AttentionResult {
  cv::Mat map;           ///< CV_32FC1 salience, >= 0
  cv::Point2d peak;      ///< most salient pixel
  float peak_salience = 0;
  cv::Point2d locus;     ///< where attention rests after persistence: the target to look at
  float locus_salience = 0;
  bool switched = false; ///< the locus moved to a new place this frame
  bool salient = false;  ///< the locus is worth looking at (>= AttentionOptions::min_salience)
  std::vector<cv::Rect> faces;  ///< detected this frame (none looked for when the face weight is 0)
};

/// Options of Attention.
struct AttentionOptions {
  Pinhole camera;  ///< see Pinhole::IsValid
  /// In [0, inf): a rival must be (1 + persistence) times as salient as the locus to
  /// take attention. 0 follows every fluctuation; large values hold gaze.
  double persistence = 0.5;
  /// Salience below which nothing is worth a look (a bare wall, a blank ceiling): the locus
  /// does not switch to such a peak. >= 0; colour alone ranges over [0, 1].
  double min_salience = 0.1;
  /// Smoothing so regions, not pixels, compete: the Gaussian's kernel size, px, >= 0 (an
  /// even size is taken as the odd one above it).
  int blur_px = 15;
  /// Colour counts by how much it stands out from its surround of this size (odd, px):
  /// a region larger than the view (the table top, a wall) is salient only at its edges,
  /// so it cannot draw the gaze on and on past the image border.
  int surround_px = 61;
  /// Salience fades to 0 over this band at the image border, where a target is cut off
  /// and the tracker's template does not fit; >= 0.
  int border_px = 16;
  double follow_radius_px = 12;   ///< the locus follows its blob this far per frame, px, >= 0
  Habituation::Options habituation;  ///< see HabituationOptions::IsValid

  /// True if every field is in range; else false naming each offending field, its value
  /// and its range in `error` (if not null).
  bool IsValid(std::string* error) const;
};

/// The attention system: feature maps combined by a weighted sum, habituation
/// subtracted, and a locus of attention that only moves to a rival that beats it by the
/// persistence margin (thesis 8.1). Not thread-safe.
class Attention {
 public:
  using Options = AttentionOptions;

  /// @throws std::invalid_argument if !options.IsValid().
  /// @throws std::runtime_error if the face cascade cannot be loaded.
  explicit Attention(const Options& options);

  void set_weights(const AttentionWeights& weights) { weights_ = weights; }
  const AttentionWeights& weights() const { return weights_; }
  void set_persistence(double persistence) { options_.persistence = persistence; }
  double persistence() const { return options_.persistence; }

  /// One frame, `dt_s` after the last, seen by the eye at `X_TorsoEye`;
  /// `ego_motion` is the image motion the eye's own rotation caused since the last frame
  /// (EgoMotion). `attended`, if given, is where gaze rests now (the
  /// tracker's target): the locus is held there until a rival wins; otherwise the locus
  /// follows its own blob. @pre rgb is CV_8UC3 of the camera's size.
  AttentionResult Update(const cv::Mat& rgb, const Eigen::Matrix3d& ego_motion,
                         const Eigen::Isometry3d& X_TorsoEye, double dt_s,
                         const cv::Point2d* attended = nullptr);

  Habituation& habituation() { return habituation_; }
  FaceDetector& faces() { return faces_; }

 private:
  /// Weights falling from 1 inside to 0 at the image border (Options::border_px), cached.
  const cv::Mat& BorderTaper(const cv::Size& size);

  Options options_;
  AttentionWeights weights_;
  MotionMap motion_;
  FaceDetector faces_;
  Habituation habituation_;
  bool has_locus_ = false;
  cv::Point2d locus_;
  cv::Mat taper_;
};

}  // namespace gazed::tracking
