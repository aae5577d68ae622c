#include "tracking/gaze_geometry.h"

#include <algorithm>
#include <cmath>

#include "common/option_checks.h"

namespace gazed::tracking {

bool Pinhole::IsValid(std::string* error) const {
  OptionChecks check;
  check.Positive("width", width);
  check.Positive("height", height);
  check.Positive("fx", fx);
  check.Positive("fy", fy);
  check.Finite("cx", cx);
  check.Finite("cy", cy);
  return check.Done(error);
}

Eigen::Vector3d Pinhole::Ray(const Eigen::Vector2d& uv) const {
  return Eigen::Vector3d((uv.x() - cx) / fx, (uv.y() - cy) / fy, 1).normalized();
}

std::optional<Eigen::Vector2d> Pinhole::Project(const Eigen::Vector3d& p_C) const {
  if (p_C.z() <= 0) return std::nullopt;
  return Eigen::Vector2d(fx * p_C.x() / p_C.z() + cx, fy * p_C.y() / p_C.z() + cy);
}

Eigen::Vector3d UnitVector(const GazeDirection& d) {
  const double c = std::cos(d.elevation_rad);
  return {c * std::cos(d.azimuth_rad), c * std::sin(d.azimuth_rad), std::sin(d.elevation_rad)};
}

GazeDirection DirectionOf(const Eigen::Vector3d& v) {
  return {std::atan2(v.y(), v.x()), std::atan2(v.z(), std::hypot(v.x(), v.y()))};
}

double AngleBetween(const GazeDirection& a, const GazeDirection& b) {
  return std::acos(std::clamp(UnitVector(a).dot(UnitVector(b)), -1.0, 1.0));
}

GazeDirection PixelToDirection(const Pinhole& camera, const Eigen::Isometry3d& X_TorsoEye, const Eigen::Vector2d& uv) {
  return DirectionOf(X_TorsoEye.linear() * camera.Ray(uv));
}

std::optional<Eigen::Vector2d> DirectionToPixel(const Pinhole& camera, const Eigen::Isometry3d& X_TorsoEye,
                                                const GazeDirection& direction) {
  return camera.Project(X_TorsoEye.linear().transpose() * UnitVector(direction));
}

std::optional<Eigen::Vector2d> PointToPixel(const Pinhole& camera, const Eigen::Isometry3d& X_TorsoEye,
                                            const Eigen::Vector3d& p_Torso) {
  return camera.Project(X_TorsoEye.inverse() * p_Torso);
}

Eigen::Vector2d PredictPixel(const Pinhole& camera, const Eigen::Isometry3d& X_TorsoEye_before,
                             const Eigen::Isometry3d& X_TorsoEye_after, const Eigen::Vector2d& uv,
                             double distance_m) {
  const Eigen::Vector3d p_Torso = X_TorsoEye_before * (distance_m * camera.Ray(uv));
  return PointToPixel(camera, X_TorsoEye_after, p_Torso).value_or(uv);
}

Eigen::Matrix3d EgoMotion(const Pinhole& camera, const Eigen::Isometry3d& X_TorsoEye_before,
                          const Eigen::Isometry3d& X_TorsoEye_after) {
  Eigen::Matrix3d K;
  K << camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1;
  return K * X_TorsoEye_after.linear().transpose() * X_TorsoEye_before.linear() * K.inverse();
}

Eigen::Vector2d Apply(const Eigen::Matrix3d& H, const Eigen::Vector2d& uv) {
  return (H * uv.homogeneous()).hnormalized();
}

std::optional<Eigen::Vector3d> Triangulate(const Pinhole& camera, const Eigen::Isometry3d& X_TorsoLeft,
                                           const Eigen::Vector2d& left_uv, const Eigen::Isometry3d& X_TorsoRight,
                                           const Eigen::Vector2d& right_uv) {
  const Eigen::Vector3d a = X_TorsoLeft.translation(), b = X_TorsoRight.translation();
  const Eigen::Vector3d u = X_TorsoLeft.linear() * camera.Ray(left_uv);
  const Eigen::Vector3d v = X_TorsoRight.linear() * camera.Ray(right_uv);
  // Closest points a + s u and b + t v of two lines.
  const Eigen::Vector3d w = a - b;
  const double uv = u.dot(v), du = u.dot(w), dv = v.dot(w);
  const double denominator = 1 - uv * uv;
  if (denominator < 1e-9) return std::nullopt;
  const double s = (uv * dv - du) / denominator, t = (dv - uv * du) / denominator;
  if (s <= 0 || t <= 0) return std::nullopt;
  return 0.5 * ((a + s * u) + (b + t * v));
}

}  // namespace gazed::tracking
