#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>

#include "robot_sim/render/camera_model.h"
#include "robot_sim/render/mesh.h"
#include "robot_sim/render/scene.h"

namespace gazed::render {

/// Off-screen OpenGL renderer of lit, textured meshes, with a matching image of object ids
/// (ground truth masks). Headless: an EGL context on Mesa's surfaceless platform (no
/// display server, no window), OpenGL 3.3+ core, rendering into a framebuffer object;
/// Mesa's llvmpipe software rasteriser serves it on a machine with no GPU.
///
/// Images are exact pinhole projections (CameraModel), sampled once per pixel centre with
/// no anti-aliasing, so every pixel of the id image belongs to exactly one object or to
/// the background. Back faces are culled (see Mesh).
///
/// Threads: not thread-safe. Use one Renderer from one thread at a time (it may be handed
/// from thread to thread between calls). Each call makes the Renderer's own GL context
/// current on the calling thread and, on return, gives the thread back the EGL context and
/// client API it had before, so a caller's own GL work is undisturbed. Separate Renderers
/// may run on separate threads at once. Nothing process-wide is changed: set
/// MESA_SHADER_CACHE_DIR (or MESA_SHADER_CACHE_DISABLE=true) before Create() to move (or
/// skip) Mesa's on-disk shader cache.
class Renderer {
 public:
  /// Creates the GL context and the shader program. The first Create() in a process
  /// loads the driver (~0.1 s with llvmpipe).
  /// @throws std::runtime_error with what failed and what to install or check if no
  /// EGL/OpenGL 3.3 core context can be made.
  static std::unique_ptr<Renderer> Create();

  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Uploads a mesh with its material; returns its handle for Instance::mesh: 0, 1, 2, ...
  /// in the order added. Meshes live as long as the Renderer.
  /// @throws std::invalid_argument if !mesh.IsValid(), the texture is not empty CV_8UC3,
  /// is larger than max_texture_size(), or is given without the mesh's uvs.
  int AddMesh(const Mesh& mesh, const Material& material);

  /// Number of meshes added so far (valid handles are 0 .. mesh_count() - 1).
  int mesh_count() const;

  /// Renders `scene` seen by `camera` at pose `X_WorldCamera` (the camera's optical frame C
  /// in the world frame W: x right, y down, z forward, as OpenCV and ROS) under `light`.
  ///
  /// Outputs (either may be nullptr to skip reading it back; not both):
  /// - `rgb`: CV_8UC3, RGB order, camera.height x camera.width; row 0 is the top of the
  ///   image and pixel (u, v) = (column, row) is centred on the pinhole projection
  ///   coordinates of CameraModel. Background pixels are background_rgb().
  /// - `ids`: CV_16UC1, the Instance::id seen at each pixel, 0 for the background.
  /// The Mats are reallocated only if their size or type differs.
  /// @throws std::invalid_argument for an invalid camera (CameraModel::IsValid), a size
  /// above max_image_size(), an unknown mesh handle, a zero or non-finite light direction,
  /// negative light intensities, or both outputs nullptr.
  void Render(const CameraModel& camera, const Eigen::Isometry3d& X_WorldCamera,
              const std::vector<Instance>& scene, const Light& light, cv::Mat* rgb,
              cv::Mat* ids);

  /// Colour of pixels where nothing is drawn, RGB 0..255; default (128, 128, 128).
  const cv::Vec3b& background_rgb() const;
  /// Sets background_rgb(); takes effect from the next Render().
  void set_background_rgb(const cv::Vec3b& rgb);

  /// Largest image width or height Render() accepts, pixels (the driver's limit).
  int max_image_size() const;
  /// Largest texture width or height AddMesh() accepts, pixels (the driver's limit).
  int max_texture_size() const;

  /// What serves the context, for logs: "OpenGL 4.5 (Core Profile) Mesa 22.3.6, llvmpipe
  /// (LLVM 15.0.6, 256 bits)".
  const std::string& gl_description() const;

 private:
  struct Impl;
  explicit Renderer(std::unique_ptr<Impl> impl);

  std::unique_ptr<Impl> impl_;
};

}  // namespace gazed::render
