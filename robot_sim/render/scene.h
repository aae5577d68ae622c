#pragma once

#include <cstdint>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>

namespace gazed::render {

/// How a mesh's surface looks: a diffuse (Lambertian) albedo, optionally textured.
struct Material {
  /// Diffuse albedo, linear RGB, each in [0, 1].
  Eigen::Vector3f rgb{0.8f, 0.8f, 0.8f};
  /// Optional texture: empty, or CV_8UC3 in RGB order (not OpenCV's usual BGR: convert
  /// with cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB)), row 0 at the top, any size up to the
  /// GL texture limit. The texel modulates `rgb`: albedo = rgb * texel / 255 per channel,
  /// so rgb = (1, 1, 1) shows the texture as it is. Sampled bilinearly with mipmaps,
  /// repeating outside [0, 1]^2; needs the mesh's uvs. Copied by Renderer::AddMesh.
  cv::Mat texture;
};

/// One placed copy of a mesh in the scene.
struct Instance {
  /// Handle returned by Renderer::AddMesh.
  int mesh = -1;
  /// Pose of the object frame O in the world frame W (rigid; metres).
  Eigen::Isometry3d X_WorldObject = Eigen::Isometry3d::Identity();
  /// Value written to the object-id image where this instance is visible, 1..65535.
  /// 0 is the background's id: an instance with id 0 is drawn in the colour image but
  /// leaves the id image at 0 (scenery that no test or evaluation wants to score).
  uint16_t id = 0;
};

/// A directional light (the sun) plus uniform ambient light. A surface point with unit
/// normal n and albedo a gets colour a * (ambient + diffuse * max(0, n . l)), clamped to
/// [0, 1], where l = -direction_W normalised points towards the light. No shadows, no
/// specular highlights.
struct Light {
  /// Direction the light travels, in the world frame W (need not be unit; not zero).
  /// The default comes down from above (W's -z) and slightly from +x and +y.
  Eigen::Vector3d direction_W{-0.3, -0.2, -1.0};
  /// Ambient intensity, >= 0: the brightness of surfaces facing away from the light.
  double ambient = 0.35;
  /// Directional (Lambert) intensity, >= 0; ambient + diffuse = 1 keeps a surface facing
  /// the light at exactly its albedo.
  double diffuse = 0.65;
};

}  // namespace gazed::render
