#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "headpose/camera_motion.h"
#include "headpose/ellipsoid_pose.h"
#include "headpose/eye_paths.h"
#include "headpose/frontal_detector.h"
#include "headpose/head_outline.h"
#include "headpose/head_pose.h"
#include "headpose/orientation_hold.h"
#include "headpose/parallel_region.h"
#include "headpose/similarity.h"
#include "headpose/skin_model.h"
#include "headpose/tracker_mesh.h"
#include "headpose/two_layer_model.h"

namespace gazed::headpose {

/// OpenCV's frontal-face cascade (Debian package opencv-data).
inline constexpr const char* kFrontalFaceCascade = "/usr/share/opencv4/haarcascades/haarcascade_frontalface_default.xml";

inline FrontalOptions DefaultFrontalOptions() {
  FrontalOptions p;
  p.cascade_path = kFrontalFaceCascade;
  return p;
}

/// Everything flat-track can be tuned by. Defaults suit 320x240 frames at 30 Hz.
struct FlatTrackOptions {
  double focal_px = 343.1;  ///< 320 px across a 50 deg horizontal field of view; > 0
  /// Head model for the Euler conversion; b (half-height) is re-measured from the outline
  /// at each frontal detection.
  EllipsoidHead head;
  double skin_inner_fraction = 0.6;  ///< of the ellipse used to initialise the skin model, (0, 1]
  double darkness_weight = 0.7;      ///< of the eye path cost; the rest is distance from skin; [0, 1]
  int lost_after_frames = 15;        ///< frames without an outline before the head is dropped, >= 0
  double drift_frames = 300;         ///< confidence falls by 1/e over this many frames after a re-initialisation, > 0
  /// When false, only the first frontal detection of a head sets its surface frame
  /// (to measure drift without re-initialisation).
  bool reinitialise = true;
  /// A frontal detection more than this (yaw or pitch, degrees, [0, 180]) from the oriented
  /// tracker's pose is taken for a false one (the cascade fires on turned faces too),
  /// unless it persists for `persistent_frontal_frames` (> 0) frames: the tracker has drifted.
  double max_reinit_change_deg = 12;
  int persistent_frontal_frames = 5;
  /// A frontal detection of an oriented head moves the surface frame n / (n + this) of the
  /// way to what it measures, n frames after the last one: the tracker's drift grows with
  /// n, a frontal measurement's error does not. 0 moves it all the way (the thesis). >= 0.
  double frontal_weight_frames = 120;
  /// Frames the last orientation is still reported (at lower confidence) after the
  /// surface frame is dropped; a head unoriented for longer is dropped and searched for
  /// again. >= 0.
  int hold_frames = 60;
  TwoLayerOptions two_layer;
  HeadOutlineOptions outline;
  TrackerMeshOptions mesh;
  ParallelRegionOptions region;
  EyePathsOptions eyes;
  FrontalOptions frontal = DefaultFrontalOptions();

  /// True if every field is in range; else false naming each offending field, its value
  /// and its range in `error` (if not null), nested options' fields after their name
  /// ("outline.num_probes 2 is not >= 5").
  bool IsValid(std::string* error) const;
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
  bool held = false;           ///< not oriented, but euler is the last orientation (for hold_frames)
  bool reinitialised = false;  ///< this frame's frontal detection set (or corrected) the surface frame
  FlatTrackCoordinates coords;
  EulerDeg euler;  ///< head_pose.h convention; roll only (from the outline) unless oriented or held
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
  std::vector<cv::Point2f> face_box;  ///< the cascade's face box corners in the image; empty without one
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
  /// @throws std::invalid_argument if !options.IsValid() or the cascade does not load.
  explicit FlatTrack(const FlatTrackOptions& options);

  /// Processes the next frame (CV_8UC3 RGB, any size; a change of size resets). `camera`
  /// is how the camera's own turn moved the image since the last frame (camera_motion.h):
  /// the head and the background are carried by it before they are looked for.
  /// @throws std::invalid_argument on an empty image or another type.
  HeadPoseEstimate Track(const cv::Mat& rgb, const CameraMotion& camera = StillCamera());
  /// Forgets the head and the history of frames.
  void Reset();

  const FlatTrackState& state() const { return state_; }

 private:
  void Detect(const cv::Mat& rgb, const cv::Mat& gray);
  void Follow(const cv::Mat& rgb, const cv::Mat& gray);
  void Lose();
  void FollowCamera(const cv::Mat& gray, const CameraMotion& camera);
  /// Body layer until the skin model exists, then skin around `around`.
  cv::Mat OutlineMask(const cv::Mat& rgb, const cv::RotatedRect& around) const;
  void UpdateSurface(const std::optional<Similarity>& motion);
  /// `image_face`: a face the full-frame cascade found, for when the patch's cascade finds none.
  void LocateEyes(const cv::Mat& rgb, const cv::Mat& gray, const std::optional<cv::Rect>& image_face = std::nullopt);
  /// The cascade's face on the face patch (`to_image` maps patch to image pixels), seen with
  /// a margin of context; else `image_face` (image pixels) if given; none off the patch's middle.
  std::optional<cv::Rect> FaceBox(const cv::Mat& gray, const cv::Mat& to_image, const std::optional<cv::Rect>& image_face);
  /// Puts the outline back round the cascade's face `box` (face-patch pixels) when their
  /// sizes disagree.
  void CorrectOutline(const cv::Rect& box, const cv::Mat& to_image);
  /// Whether the estimate is further from frontal than a re-initialisation may move it.
  bool FarFromFrontal() const;
  /// Whether this frame's frontal detection may set the surface frame.
  bool MayReinitialise() const;
  void Reinitialise(const cv::Mat& rgb);
  void Estimate(double fit_error);

  FlatTrackOptions options_;
  TwoLayerModel two_layer_;
  TrackerMesh mesh_;
  ParallelRegion region_;
  SkinModel skin_;
  FrontalDetector frontal_;
  EllipsoidHead head_model_;
  cv::Mat prev_gray_;
  bool head_ = false;
  bool oriented_ = false;
  bool initialised_ = false;  // the surface frame has been set since the head was found
  int missed_ = 0;
  int frontal_run_ = 0;  // consecutive frames with a frontal detection
  int unoriented_run_ = 0;  // consecutive tracked frames without a surface frame
  OrientationHold hold_;
  int frames_since_reinit_ = 0;
  Similarity surface_to_image_;
  double tilt_offset_ = 0;  // surface frame angle less the outline's tilt at re-initialisation, rad
  FlatTrackState state_;
};

}  // namespace gazed::headpose
