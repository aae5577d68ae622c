#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "ellipsoid_pose.h"
#include "eye_paths.h"
#include "frontal_detector.h"
#include "head_outline.h"
#include "head_pose.h"
#include "parallel_region.h"
#include "similarity.h"
#include "skin_model.h"
#include "tracker_mesh.h"
#include "two_layer_model.h"

namespace gazed::headpose {

/// OpenCV's frontal-face cascade (Debian package opencv-data).
inline constexpr const char* kFrontalFaceCascade = "/usr/share/opencv4/haarcascades/haarcascade_frontalface_default.xml";

inline FrontalParams DefaultFrontalParams() {
  FrontalParams p;
  p.cascade_path = kFrontalFaceCascade;
  return p;
}

/// Everything flat-track can be tuned by. Defaults suit 320x240 frames at 30 Hz.
struct FlatTrackParams {
  double focal_px = 343.1;  ///< 320 px across a 50 deg horizontal field of view
  /// Head model for the Euler conversion; b (half-height) is re-measured from the outline
  /// at each frontal detection.
  EllipsoidHead head;
  double skin_inner_fraction = 0.6;  ///< of the ellipse used to initialise the skin model
  double darkness_weight = 0.7;      ///< of the eye path cost; the rest is distance from skin
  int lost_after_frames = 15;        ///< frames without an outline before the head is dropped
  double drift_frames = 300;         ///< confidence falls by 1/e over this many frames after a re-initialisation
  TwoLayerParams two_layer;
  HeadOutlineParams outline;
  TrackerMeshParams mesh;
  ParallelRegionParams region;
  EyePathsParams eyes;
  FrontalParams frontal = DefaultFrontalParams();
};

/// The flat-track compound coordinate system (thesis 8.7, figure 8-12).
struct FlatTrackCoordinates {
  double x = 0, y = 0;  ///< image position of the parallel region, px
  double z = 0;         ///< scale: px per head half-width at the parallel region
  double theta = 0;     ///< in-plane rotation of the surface frame, radians, clockwise
  double sx = 0, sy = 0;  ///< surface coordinate of the parallel region, head half-widths from the nose bridge
};

/// One frame's output.
struct HeadPoseEstimate {
  bool tracked = false;        ///< a head outline is being followed
  bool oriented = false;       ///< surface coordinates exist (a frontal pose has been seen)
  bool reinitialised = false;  ///< this frame's frontal detection reset the surface frame
  FlatTrackCoordinates coords;
  EulerDeg euler;  ///< head_pose.h convention; roll only (from the outline) until oriented
  /// Head centre in the camera frame, in head half-widths (depth known only up to scale).
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  double confidence = 0;  ///< [0, 1]: 0 untracked, low before orientation, decays with drift
};

/// What is needed to draw the tracker (DrawFlatTrack) or inspect it.
struct FlatTrackState {
  HeadPoseEstimate estimate;
  cv::RotatedRect outline;
  std::vector<cv::Point2f> probe_hits;
  std::vector<MeshNode> mesh;
  cv::Point2f region_centre;
  double region_radius = 0;
  EyePair eyes;  ///< image coordinates
  FrontalResult frontal;
  Similarity surface_to_image;  ///< surface coordinates (from the bridge) to image, px
  double focal_px = 0;
  cv::Point2d principal_point;
};

/// Flat-track head pose tracker: head detection by the two-layer model, head outline by
/// probes and an ellipse, a mesh of template trackers over the head, the parallel
/// region and its surface coordinates, frontal-pose re-initialisation found by eye paths
/// and symmetry, and an ellipsoid head for Euler angles. One instance per video stream;
/// not thread-safe.
class FlatTrack {
 public:
  /// @throws std::invalid_argument on a non-positive focal length or a cascade that does not load.
  explicit FlatTrack(const FlatTrackParams& params);

  /// Processes the next frame (CV_8UC3 BGR, any size; a change of size resets).
  /// @throws std::invalid_argument on an empty image or another type.
  HeadPoseEstimate Track(const cv::Mat& bgr);
  /// Forgets the head and the history of frames.
  void Reset();

  const FlatTrackState& state() const { return state_; }

 private:
  void Detect(const cv::Mat& bgr, const cv::Mat& gray);
  void Follow(const cv::Mat& bgr, const cv::Mat& gray);
  void Lose();
  /// Body layer, with skin around `around` once the skin model exists.
  cv::Mat OutlineMask(const cv::Mat& bgr, const cv::RotatedRect& around) const;
  void UpdateSurface(const std::optional<Similarity>& motion);
  void LocateEyes(const cv::Mat& bgr, const cv::Mat& gray);
  void Reinitialise(const cv::Mat& bgr);
  void Estimate(double fit_error);

  FlatTrackParams params_;
  TwoLayerModel two_layer_;
  TrackerMesh mesh_;
  ParallelRegion region_;
  SkinModel skin_;
  FrontalDetector frontal_;
  EllipsoidHead head_model_;
  cv::Mat prev_gray_;
  bool head_ = false;
  bool oriented_ = false;
  int missed_ = 0;
  int frames_since_reinit_ = 0;
  Similarity surface_to_image_;
  FlatTrackState state_;
};

}  // namespace gazed::headpose
