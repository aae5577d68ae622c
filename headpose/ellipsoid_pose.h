#pragma once

#include <string>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "headpose/head_pose.h"

namespace gazed::headpose {

/// The simple ellipsoidal head model that turns flat-track coordinates into Euler angles
/// (thesis 8.7.1). Head frame as in head_pose.h (x right, y down, face along -z);
/// lengths in units of the head's half-width `a`.
struct EllipsoidHead {
  double a = 1;     ///< half-width, > 0
  double b = 1.3;   ///< half-height, from the outline's aspect ratio, > 0
  double c = 1.25;  ///< half-depth (anthropometric: not visible from the front), > 0
  /// Surface coordinate of the nose bridge, the surface origin, relative to the front
  /// point (0, 0, -c): the bridge sits above it. Finite.
  cv::Point2d bridge{0, -0.3};

  /// True if every field is in range; else false naming each offending field, its value
  /// and its range in `error` (if not null).
  bool IsValid(std::string* error) const;
};

/// The surface is flattened the way flat-track integrates it: turning the head by d(phi)
/// slides the surface under the parallel region by the support distance h(n) = |P . n|
/// of the point P with normal n facing the camera, so s.x = integral of h over the
/// normal's longitude phi (the a-c section) and s.y over its latitude lambda (the b-c
/// section), in units of `a`, from the front point, positive right and down. The normal
/// at (phi, lambda) is (sin phi cos lambda, sin lambda, -cos phi cos lambda).
cv::Point2d SurfaceFromAngles(const EllipsoidHead& head, double phi, double lambda);
/// Inverse of SurfaceFromAngles for |phi|, |lambda| < 90 deg: (phi, lambda).
cv::Point2d AnglesFromSurface(const EllipsoidHead& head, const cv::Point2d& s);

/// The point (head frame) whose normal is at the angles of surface coordinate `s`.
Eigen::Vector3d PointFromSurface(const EllipsoidHead& head, const cv::Point2d& s);

/// What flat-track sees of a head pose: the surface point (relative to the front point)
/// whose normal faces the camera, and the image angle (radians, clockwise) of the
/// surface's x axis there.
struct FlatTrackView {
  cv::Point2d s;
  double theta = 0;
};

/// `ray`: unit direction from the camera to the head (camera frame).
FlatTrackView ViewFromEuler(const EllipsoidHead& head, const EulerDeg& euler, const Eigen::Vector3d& ray);

/// The head orientation in which surface point `s` (relative to the front point) faces
/// the camera along `ray` with its x axis at image angle `theta`; solved with Ceres.
EulerDeg EulerFromView(const EllipsoidHead& head, const FlatTrackView& view, const Eigen::Vector3d& ray);

}  // namespace gazed::headpose
