#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>

#include "headpose/bu_dataset.h"
#include "headpose/head_pose.h"
#include "robot_sim/render/head_model.h"

namespace gazed::bu_generate {

/// How one head-pose sequence looks and moves. Defaults give the BU dataset's layout and
/// motion ranges: 200 frames of 320x240 at 30 Hz, yaw to +-40 deg, pitch and roll to
/// +-25 deg, with translation and a change of scale (distance).
struct SequenceOptions {
  int frames = 200;                ///< > 0
  cv::Size size{320, 240};         ///< px, each side > 0
  double horizontal_fov_deg = 50;  ///< (0, 180)
  double fps = 30;                 ///< > 0
  double distance_m = 0.75;        ///< of the head centre at rest, > 0
  /// Largest excursions from the frontal pose, each in [0, 90] (beyond, the camera sees
  /// the back of the head).
  double max_yaw_deg = 40, max_pitch_deg = 25, max_roll_deg = 25;
  double max_shift_m = 0.06;       ///< sideways and up-down, >= 0
  double max_depth_change_m = 0.12;  ///< towards and away from the camera, in [0, distance_m)
  double noise_sigma = 2.0;        ///< sensor noise, grey levels (0 for none), >= 0
  bool clutter = true;             ///< a cluttered wall behind the person, else a plain one
  /// A photograph (any file OpenCV reads) on the wall behind the person instead: real
  /// clutter, skin-toned or textured. Empty: `clutter` decides.
  std::string background_photo;
  double light_azimuth_deg = 20;   ///< where the light comes from, left (-) or right (+), [-180, 180]
  double ambient = 0.4;            ///< light intensity everywhere, [0, 1]; the light's own is 1 - ambient
  uint32_t seed = 1;               ///< any: the same seed gives the same sequence

  /// True if every field is in range; else false naming each offending field, its value
  /// and its range in `error` (if not null).
  bool IsValid(std::string* error) const;
};

/// Pose of the head in the camera frame at every frame: angles in the head_pose.h
/// convention, position of the head centre in metres. Starts frontal at rest (as a BU
/// subject does); each sequence has a dominant motion chosen by the seed, the others
/// smaller, all smooth (sums of sinusoids).
/// @throws std::invalid_argument if !options.IsValid().
std::vector<headpose::BuPoseRow> MakeTrajectory(const SequenceOptions& options);

/// Renders one frame per trajectory row: the head model wearing `head_texture` (from
/// render::LoadHeadTexture), on a torso, before the wall, lit and noised. RGB frames.
class SequenceRenderer {
 public:
  /// @throws std::invalid_argument if !options.IsValid(); std::runtime_error naming the
  /// file if the background photo cannot be read.
  SequenceRenderer(const SequenceOptions& options, const render::HeadModel& model, const cv::Mat& head_texture);
  ~SequenceRenderer();
  SequenceRenderer(const SequenceRenderer&) = delete;
  SequenceRenderer& operator=(const SequenceRenderer&) = delete;

  cv::Mat Render(const headpose::BuPoseRow& pose);
  /// Focal length of the camera, pixels (for trackers that want it).
  double focal_px() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Writes DIR/NAME.avi (MJPG) and DIR/NAME.dat; `progress(frame)` after each frame.
/// @throws std::invalid_argument if !options.IsValid().
/// @throws std::runtime_error if the video or truth cannot be written.
void WriteSequence(const std::string& dir, const std::string& name, const SequenceOptions& options,
                   const render::HeadModel& model, const cv::Mat& head_texture,
                   const std::function<void(int)>& progress = {});

/// R_camera_model for head angles: the head model's frame (+x through the face, +z up)
/// turned so that at zero it faces the camera upright.
Eigen::Matrix3d CameraFromModel(const headpose::EulerDeg& angles);

}  // namespace gazed::bu_generate
