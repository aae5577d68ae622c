#pragma once

#include <optional>
#include <string>

#include <Eigen/Geometry>

namespace gazed::tracking {

/// A pinhole camera without distortion (OpenCV's convention: integer (u, v) is the centre
/// of the pixel in column u, row v; optical frame x right, y down, z forward). The
/// defaults are the simulated eye: 320 x 240, 60 degrees horizontal field of view.
struct Pinhole {
  int width = 320, height = 240;  ///< pixels, > 0
  double fx = 277.1, fy = 277.1;  ///< pixels, > 0
  double cx = 159.5, cy = 119.5;  ///< pixels, finite

  /// True if every field is in range; else false naming each offending field, its value
  /// and its range in `error` (if not null).
  bool IsValid(std::string* error) const;

  /// Unit ray through pixel (u, v) in the optical frame.
  Eigen::Vector3d Ray(const Eigen::Vector2d& uv) const;
  /// Pixel of a point in the optical frame; nullopt behind the camera (z <= 0).
  std::optional<Eigen::Vector2d> Project(const Eigen::Vector3d& p_C) const;
  Eigen::Vector2d centre() const { return {cx, cy}; }
};

/// A direction in the torso frame (z up, x forward, y left): azimuth about z from x
/// towards y (positive left), elevation above the x-y plane (positive up), radians.
struct GazeDirection {
  double azimuth_rad = 0, elevation_rad = 0;
};

Eigen::Vector3d UnitVector(const GazeDirection& direction);
/// @pre v is not zero.
GazeDirection DirectionOf(const Eigen::Vector3d& v_Torso);
/// Angle between two directions, radians.
double AngleBetween(const GazeDirection& a, const GazeDirection& b);

/// Direction in the torso frame of the ray through pixel `uv` of the eye at `X_TorsoEye`.
GazeDirection PixelToDirection(const Pinhole& camera, const Eigen::Isometry3d& X_TorsoEye,
                               const Eigen::Vector2d& uv);
/// Pixel where a direction (a point at infinity) appears; nullopt if behind the eye.
std::optional<Eigen::Vector2d> DirectionToPixel(const Pinhole& camera, const Eigen::Isometry3d& X_TorsoEye,
                                                const GazeDirection& direction);
/// Pixel where a torso-frame point appears; nullopt if behind the eye.
std::optional<Eigen::Vector2d> PointToPixel(const Pinhole& camera, const Eigen::Isometry3d& X_TorsoEye,
                                            const Eigen::Vector3d& p_Torso);

/// Where a point seen at `uv` from `X_TorsoEye_before` appears from `X_TorsoEye_after`,
/// for a point `distance_m` along the ray: the image shift the robot's own eye motion
/// causes. Falls back to `uv` if the point would be behind the eye.
Eigen::Vector2d PredictPixel(const Pinhole& camera, const Eigen::Isometry3d& X_TorsoEye_before,
                             const Eigen::Isometry3d& X_TorsoEye_after, const Eigen::Vector2d& uv,
                             double distance_m);

/// The image motion an eye's own rotation causes, as a homography of pixels (homogeneous,
/// before -> after): K R_after^T R_before K^-1. Exact for distant points; the translation
/// of the eye (~0.1 m lever arm) adds parallax on near ones.
Eigen::Matrix3d EgoMotion(const Pinhole& camera, const Eigen::Isometry3d& X_TorsoEye_before,
                          const Eigen::Isometry3d& X_TorsoEye_after);
/// A pixel moved by a homography.
Eigen::Vector2d Apply(const Eigen::Matrix3d& H, const Eigen::Vector2d& uv);

/// The point nearest both rays (left pixel in the left eye, right pixel in the right eye),
/// torso frame; nullopt if the rays are parallel or it lies behind either eye.
std::optional<Eigen::Vector3d> Triangulate(const Pinhole& camera, const Eigen::Isometry3d& X_TorsoLeft,
                                           const Eigen::Vector2d& left_uv, const Eigen::Isometry3d& X_TorsoRight,
                                           const Eigen::Vector2d& right_uv);

}  // namespace gazed::tracking
