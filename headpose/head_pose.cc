#include "headpose/head_pose.h"

#include <algorithm>
#include <cmath>

#include "common/units.h"

namespace gazed::headpose {

Eigen::Matrix3d RotationFromEuler(const EulerDeg& e) {
  using Eigen::AngleAxisd;
  using Eigen::Vector3d;
  return (AngleAxisd(Rad(e.yaw), Vector3d::UnitY()) * AngleAxisd(Rad(e.pitch), Vector3d::UnitX()) *
          AngleAxisd(Rad(e.roll), Vector3d::UnitZ()))
      .toRotationMatrix();
}

EulerDeg EulerFromRotation(const Eigen::Matrix3d& r) {
  // R = Ry(a) Rx(b) Rz(c): r(1,2) = -sin b, r(0,2) = sin a cos b, r(2,2) = cos a cos b,
  // r(1,0) = cos b sin c, r(1,1) = cos b cos c.
  const double pitch = std::asin(std::clamp(-r(1, 2), -1.0, 1.0));
  const double yaw = std::atan2(r(0, 2), r(2, 2));
  const double roll = std::atan2(r(1, 0), r(1, 1));
  return {Deg(yaw), Deg(pitch), Deg(roll)};
}

}  // namespace gazed::headpose
