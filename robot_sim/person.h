#pragma once

#include <Eigen/Geometry>

#include "robot_sim/scene.h"

namespace gazed::sim {

/// Pose of the person's head at sim time `t_s`: the head frame (x out through the face,
/// y to the person's left, z up) in the world. At rest the person faces the robot (world
/// -x); yaw, pitch and roll about the head's own z, y and x, and the translation, are
/// sinusoids of the spec's amplitudes at incommensurate frequencies, so the motion covers
/// its range without repeating for many periods. Pure: the same t gives the same pose.
Eigen::Isometry3d PersonHeadPose(const PersonSpec& person, double t_s);

}  // namespace gazed::sim
