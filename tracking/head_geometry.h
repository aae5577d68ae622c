#pragma once

#include <array>
#include <string>

#include <Eigen/Geometry>

namespace gazed::tracking {

/// The seven head joints, in the robot's command order: neck pan and tilt, head tilt and
/// roll, one tilt for both eyes, a pan for each eye.
enum class Joint { kNeckPan, kNeckTilt, kHeadTilt, kHeadRoll, kEyeTilt, kLeftEyePan, kRightEyePan };
inline constexpr int kJointCount = 7;

/// Joint angles in radians, indexed by Joint. Pan is positive to the left, tilt positive
/// looking down, roll positive about the forward axis.
using JointAngles = std::array<double, kJointCount>;

inline double& At(JointAngles& q, Joint joint) { return q[static_cast<int>(joint)]; }
inline double At(const JointAngles& q, Joint joint) { return q[static_cast<int>(joint)]; }

enum class Side { kLeft, kRight };

/// Link offsets of the head, metres: where each joint axis sits in its parent link's frame
/// (the torso frame for neck pan). The torso frame is z up, x forward, y left. Each link
/// frame is its parent's, moved to the joint and turned by the joint angle about the axis
/// (pan: z, tilt: y, roll: x). The defaults are the simulated robot's. Every offset is
/// finite.
struct HeadGeometry {
  Eigen::Vector3d neck_pan_at{0, 0, 1.20};
  Eigen::Vector3d neck_tilt_at{0, 0, 0.04};
  Eigen::Vector3d head_tilt_at{0, 0, 0.10};
  Eigen::Vector3d head_roll_at{0, 0, 0.03};
  Eigen::Vector3d eye_tilt_at{0.09, 0, 0.04};
  /// The left eye's pan axis in the eye-tilt link; the right eye's is mirrored in y.
  Eigen::Vector3d left_eye_pan_at{0.01, 0.035, 0};

  /// True if every offset is finite; else false naming each offending one in `error`
  /// (if not null).
  bool IsValid(std::string* error) const;
};

/// Head link (the one carrying the gyro, after head roll) in the torso frame.
Eigen::Isometry3d X_TorsoHead(const HeadGeometry& geometry, const JointAngles& q);

/// Camera optical frame of an eye in the torso frame: x right, y down, z along the gaze,
/// the origin at the centre of projection (on the eye's pan axis).
Eigen::Isometry3d X_TorsoEye(const HeadGeometry& geometry, const JointAngles& q, Side side);

/// Eye angles, radians, in the sense of JointAngles.
struct EyeAngles {
  double tilt = 0, left_pan = 0, right_pan = 0;
};

/// The eye tilt and pans that put `p_Torso` on both optical axes with the neck and head
/// joints of `q` (its eye angles are ignored): conjunctive and vergence angles at once.
/// @pre p_Torso is in front of the eyes.
EyeAngles FixateEyes(const HeadGeometry& geometry, const JointAngles& q, const Eigen::Vector3d& p_Torso);

/// Neck pan and tilt that turn the head (eyes centred, head tilt and roll as in `q`)
/// towards `p_Torso`, by fixed-point passes through the link offsets.
std::array<double, 2> OrientNeck(const HeadGeometry& geometry, const JointAngles& q,
                                 const Eigen::Vector3d& p_Torso);

}  // namespace gazed::tracking
