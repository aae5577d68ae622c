#include "robot_sim/person.h"

#include <cmath>

#include "common/units.h"

namespace gazed::sim {
namespace {

double Wave(double amplitude, double t_s, double period_s, double frequency_ratio, double phase) {
  return amplitude * std::sin(2 * M_PI * frequency_ratio * t_s / period_s + phase);
}

}  // namespace

Eigen::Isometry3d PersonHeadPose(const PersonSpec& person, double t_s) {
  const Eigen::Vector3d& r = person.rotation_amplitude_deg;
  const Eigen::Vector3d& p = person.translation_amplitude_m;
  const double period = person.period_s;
  const double yaw = Wave(Rad(r.x()), t_s, period, 1.0, 0.0);
  const double pitch = Wave(Rad(r.y()), t_s, period, 1.3, 0.5);
  const double roll = Wave(Rad(r.z()), t_s, period, 1.7, 1.0);
  Eigen::Isometry3d X_WorldHead = Eigen::Isometry3d::Identity();
  X_WorldHead.translation() =
      person.head_position + Eigen::Vector3d(Wave(p.x(), t_s, period, 0.7, 0.0),
                                             Wave(p.y(), t_s, period, 1.1, 0.3),
                                             Wave(p.z(), t_s, period, 1.9, 0.7));
  X_WorldHead.linear() = (Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()) *  // facing the robot
                          Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
                          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
                          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
                             .toRotationMatrix();
  return X_WorldHead;
}

}  // namespace gazed::sim
