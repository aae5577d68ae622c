#pragma once

#include <Eigen/Geometry>

namespace gazed::headpose {

/// Head orientation as Euler angles in degrees, in the camera's frame (x right, y down,
/// z forward along the optical axis). At zero the head faces the camera upright: its
/// frame is the camera's, with the face looking back along -z.
///
///   R_camera_head = R_y(yaw) * R_x(pitch) * R_z(roll)
///
/// so, as seen in the image: positive yaw turns the face towards image left (the
/// subject's right), positive pitch tips the face down, positive roll tilts the head
/// clockwise. Every producer (generator, dataset reader, flat-track, baseline) and the
/// evaluation use this one convention.
struct EulerDeg {
  double yaw = 0;
  double pitch = 0;
  double roll = 0;
};

/// A point a tracker follows on the head, in image px: a flat-track mesh node, `side` the
/// sign of its surface coordinate s_x (fig. 8-19; 0 before the surface frame is set), or
/// one of the landmark baseline's 68 landmarks (side 0).
struct TrackedPoint {
  float u = 0, v = 0;
  int side = 0;
};

Eigen::Matrix3d RotationFromEuler(const EulerDeg& e);
/// Inverse of RotationFromEuler for |pitch| < 90 deg; `r` must be a rotation.
EulerDeg EulerFromRotation(const Eigen::Matrix3d& r);

}  // namespace gazed::headpose
