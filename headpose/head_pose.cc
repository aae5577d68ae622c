#include "headpose/head_pose.h"

#include <algorithm>
#include <cmath>

namespace gazed::headpose {
namespace {

constexpr double kDegToRad = M_PI / 180.0;

}  // namespace

Eigen::Matrix3d RotationFromEuler(const EulerDeg& e) {
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  return (AngleAxisd(e.yaw * kDegToRad, Vector3d::UnitY()) * AngleAxisd(e.pitch * kDegToRad, Vector3d::UnitX()) *
          AngleAxisd(e.roll * kDegToRad, Vector3d::UnitZ()))
      .toRotationMatrix();
}

EulerDeg EulerFromRotation(const Eigen::Matrix3d& r) {
  // R = Ry(a) Rx(b) Rz(c): r(1,2) = -sin b, r(0,2) = sin a cos b, r(2,2) = cos a cos b,
  // r(1,0) = cos b sin c, r(1,1) = cos b cos c.
  const double pitch = std::asin(std::clamp(-r(1, 2), -1.0, 1.0));
  const double yaw = std::atan2(r(0, 2), r(2, 2));
  const double roll = std::atan2(r(1, 0), r(1, 1));
  return {yaw / kDegToRad, pitch / kDegToRad, roll / kDegToRad};
}

}  // namespace gazed::headpose
