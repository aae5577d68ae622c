#pragma once

#include <array>
#include <string>

#include <Eigen/Geometry>

namespace gazed::tracking {

/// The six joints of an arm, in the robot's command order (thesis figure 2-2): shoulder
/// pitch and roll, elbow yaw and pitch, wrist yaw and the flipper's pitch. 0 hangs the arm
/// straight down; pitch is positive swinging forward, shoulder roll swinging out sideways.
inline constexpr int kArmJointCount = 6;
using ArmAngles = std::array<double, kArmJointCount>;

enum class ArmSide { kLeft, kRight };

/// The arm's own model (self-knowledge, not the world's truth): link lengths, the shoulder's
/// place in the torso frame (z up, x forward, y left) and each joint's range. The defaults
/// are the simulated robot's. Every field is finite, lengths > 0, min < max.
struct ArmGeometry {
  double shoulder_height_m = 1.00;
  double shoulder_offset_m = 0.22;  ///< |y| of each shoulder
  double upper_arm_m = 0.28, forearm_m = 0.28, flipper_m = 0.14;
  ArmAngles min_rad{-1.0472, -0.5236, -1.5708, -0.0873, -1.5708, -1.5708};
  ArmAngles max_rad{2.6180, 1.5708, 1.5708, 2.4435, 1.5708, 1.5708};

  /// True if every field is in range; else false naming each offending one.
  bool IsValid(std::string* error) const;
};

/// The flipper's tip in the torso frame.
Eigen::Vector3d FlipperTip(const ArmGeometry& geometry, ArmSide side, const ArmAngles& q);

/// Each link's far end in the torso frame, shoulder first, flipper tip last: the arm as a
/// polyline, to project into an eye.
std::array<Eigen::Vector3d, 4> ArmPolyline(const ArmGeometry& geometry, ArmSide side, const ArmAngles& q);

/// What the three joints the tip's place leaves free do.
enum class ReachPosture {
  kNearStart,    ///< stay near the start
  /// Raise the wrist above the tip as far as the reach allows, the flipper hanging: the
  /// forearm then passes above what stands about the tip, not flat along the table. Each
  /// call turns them a bounded step that way, so that along a path of waypoints, each
  /// solved from the last, the pose comes about over some tenths of a second, not in a jump.
  kWristRaised,
};

/// Joint angles within range that put the flipper tip at `p_Torso`, by damped least squares
/// from `start` (the previous waypoint, for a smooth path). `error_m` (if not null) gets
/// how far the tip stays from the target: more than a centimetre means out of reach.
ArmAngles SolveReach(const ArmGeometry& geometry, ArmSide side, const Eigen::Vector3d& p_Torso,
                     const ArmAngles& start, double* error_m = nullptr,
                     ReachPosture posture = ReachPosture::kNearStart);

}  // namespace gazed::tracking
