#pragma once

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "head_pose.h"

namespace gazed::headpose {

/// The simple ellipsoidal head model that turns flat-track coordinates into Euler angles
/// (thesis 8.7.1). Head frame as in head_pose.h (x right, y down, face along -z);
/// lengths in units of the head's half-width `a`.
struct EllipsoidHead {
  double a = 1;     ///< half-width
  double b = 1.3;   ///< half-height, from the outline's aspect ratio
  double c = 1.25;  ///< half-depth (anthropometric: not visible from the front)
  /// Surface coordinate of the nose bridge, the surface origin, relative to the front
  /// point (0, 0, -c): the bridge sits above it.
  cv::Point2d bridge{0, -0.3};
};

/// The surface is flattened by arc length: s.x along the equator from the front point,
/// s.y along the central meridian, both in units of `a`, positive right and down.
/// (u, v): longitude and latitude of P(u, v) = (a sin u cos v, b sin v, -c cos u cos v).
cv::Point2d SurfaceFromAngles(const EllipsoidHead& head, double u, double v);
/// Inverse of SurfaceFromAngles for |u|, |v| < 90 deg.
cv::Point2d AnglesFromSurface(const EllipsoidHead& head, const cv::Point2d& s);

/// The point P(u, v) (head frame) at surface coordinate `s` (relative to the front point).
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
