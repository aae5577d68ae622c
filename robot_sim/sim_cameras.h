#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>

#include "robot_sim/render/camera_model.h"
#include "robot_sim/render/renderer.h"
#include "robot_sim/sim_world.h"

namespace gazed::sim {

/// The renderer's mesh of a visual, and its material: its colour, its texture, a face on a
/// person's head.
render::Mesh MeshOf(const Visual& visual);
render::Material MaterialOf(const Visual& visual);

/// One rendered eye image with what the simulator knows about it.
struct EyeImage {
  cv::Mat rgb;                      ///< CV_8UC3, RGB: what perception may see
  cv::Mat truth_ids;                ///< CV_16UC1 ground-truth ids (Visual::truth_id): tests only
  Eigen::Isometry3d X_WorldCamera;  ///< optical frame of the eye when it was taken
  double sim_time_s = 0;
};

/// What one eye's frame needs from the world, read while the world is held still so the
/// frame can be drawn while it steps on.
struct EyeView {
  std::vector<Eigen::Isometry3d> X_WorldVisual;  ///< per visual, in SimWorld::visuals() order
  Eigen::Isometry3d X_WorldCamera;
  double sim_time_s = 0;
};

/// The camera in each eye of a SimWorld (thesis 2.1.2), rendered off-screen with the
/// project's one renderer. Not thread-safe; the world must outlive it and must not step
/// during Render() or Capture(); Draw() does not touch the world.
class SimCameras {
 public:
  struct Options {
    /// Both eyes; default 320x240, 60 deg horizontal. See render::CameraModel::IsValid.
    render::CameraModel camera;
    /// The room's light comes from above and behind the robot, so what the robot faces
    /// (the objects' near sides, the person's face) is lit. Its direction finite and not
    /// zero, ambient and diffuse intensities finite and >= 0.
    render::Light light = [] {
      render::Light l;
      l.direction_W = {0.4, -0.2, -1.0};
      return l;
    }();

    /// True if every field is in range; else false naming each offending field, its value
    /// and its range in `error` (if not null).
    bool IsValid(std::string* error) const;
  };

  /// Uploads the world's visuals. @throws std::invalid_argument if !options.IsValid().
  /// @throws std::runtime_error if no GL context can be made or a texture cannot be read.
  SimCameras(const SimWorld& world, const Options& options);
  ~SimCameras();

  EyeImage Render(Eye eye) { return Draw(Capture(eye)); }
  EyeView Capture(Eye eye) const;
  EyeImage Draw(const EyeView& view);
  const render::CameraModel& camera() const { return options_.camera; }

 private:
  const SimWorld& world_;
  Options options_;
  std::unique_ptr<render::Renderer> renderer_;
  std::vector<render::Instance> instances_;  // one per visual, poses updated per frame
};

}  // namespace gazed::sim
