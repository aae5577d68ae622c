#include "tracking/arm_geometry.h"

#include <algorithm>

#include "common/option_checks.h"

namespace gazed::tracking {

bool ArmGeometry::IsValid(std::string* error) const {
  OptionChecks check;
  check.Finite("shoulder_height_m", shoulder_height_m);
  check.Finite("shoulder_offset_m", shoulder_offset_m);
  check.Positive("upper_arm_m", upper_arm_m);
  check.Positive("forearm_m", forearm_m);
  check.Positive("flipper_m", flipper_m);
  for (int j = 0; j < kArmJointCount; ++j) {
    if (!(min_rad[j] < max_rad[j])) {  // false for a NaN too
      check.Add("joint " + std::to_string(j) + ": min_rad " + std::to_string(min_rad[j]) + " must be below max_rad " +
                std::to_string(max_rad[j]));
    }
  }
  return check.Done(error);
}

namespace {

// Each joint's frame on its parent's: moved to the joint, turned about its axis. Pitch turns
// about -y, so that positive swings forward.
struct Joints {
  std::array<Eigen::Isometry3d, kArmJointCount> X_ParentJoint;
  std::array<Eigen::Vector3d, kArmJointCount> axis;
};

Joints JointsOf(const ArmGeometry& g, ArmSide side) {
  const double s = side == ArmSide::kLeft ? 1 : -1;
  const Eigen::Vector3d pitch(0, -1, 0), yaw(0, 0, 1);
  const Eigen::Vector3d at[kArmJointCount] = {{0, s * g.shoulder_offset_m, g.shoulder_height_m}, {0, 0, 0},
                                              {0, 0, -g.upper_arm_m}, {0, 0, 0},
                                              {0, 0, -g.forearm_m}, {0, 0, 0}};
  Joints joints;
  joints.axis = {pitch, Eigen::Vector3d(s, 0, 0), yaw, pitch, yaw, pitch};
  for (int j = 0; j < kArmJointCount; ++j) {
    joints.X_ParentJoint[j] = Eigen::Isometry3d::Identity();
    joints.X_ParentJoint[j].translate(at[j]);
  }
  return joints;
}

// The frames of joints 0..5 turned by q, in the torso frame.
std::array<Eigen::Isometry3d, kArmJointCount> Frames(const Joints& joints, const ArmAngles& q) {
  std::array<Eigen::Isometry3d, kArmJointCount> X;
  Eigen::Isometry3d parent = Eigen::Isometry3d::Identity();
  for (int j = 0; j < kArmJointCount; ++j) {
    X[j] = parent * joints.X_ParentJoint[j] * Eigen::AngleAxisd(q[j], joints.axis[j]);
    parent = X[j];
  }
  return X;
}

}  // namespace

Eigen::Vector3d FlipperTip(const ArmGeometry& g, ArmSide side, const ArmAngles& q) {
  return Frames(JointsOf(g, side), q).back() * Eigen::Vector3d(0, 0, -g.flipper_m);
}

std::array<Eigen::Vector3d, 4> ArmPolyline(const ArmGeometry& g, ArmSide side, const ArmAngles& q) {
  const auto X = Frames(JointsOf(g, side), q);
  return {X[0].translation(), X[2].translation(), X[4].translation(), X[5] * Eigen::Vector3d(0, 0, -g.flipper_m)};
}

namespace {

// Damped least-squares steps of the tip to `p_Torso` from `q`; given `wrist_goal`, each step
// also moves the wrist towards it, within what leaves the tip where it is.
ArmAngles Reach(const ArmGeometry& g, const Joints& joints, const Eigen::Vector3d& p_Torso, ArmAngles q,
                int iterations, const Eigen::Vector3d* wrist_goal) {
  constexpr double kDamping = 0.05, kPostureGain = 0.5;
  using Jacobian = Eigen::Matrix<double, 3, kArmJointCount>;
  for (int iteration = 0; iteration < iterations; ++iteration) {
    const auto X = Frames(joints, q);
    const Eigen::Vector3d tip = X.back() * Eigen::Vector3d(0, 0, -g.flipper_m), wrist = X.back().translation();
    const Eigen::Vector3d error = p_Torso - tip;
    if (wrist_goal == nullptr && error.norm() < 1e-4) break;
    Jacobian J, J_wrist;
    for (int j = 0; j < kArmJointCount; ++j) {
      const Eigen::Vector3d w = X[j].linear() * joints.axis[j];
      J.col(j) = w.cross(tip - X[j].translation());
      J_wrist.col(j) = w.cross(wrist - X[j].translation());
    }
    const Eigen::Matrix3d A = J * J.transpose() + kDamping * kDamping * Eigen::Matrix3d::Identity();
    const Eigen::Matrix<double, kArmJointCount, 3> J_pinv = J.transpose() * A.inverse();
    Eigen::Matrix<double, kArmJointCount, 1> dq = J_pinv * error;
    if (wrist_goal != nullptr) {
      const Eigen::Matrix<double, kArmJointCount, kArmJointCount> null =
          Eigen::Matrix<double, kArmJointCount, kArmJointCount>::Identity() - J_pinv * J;
      dq += null * (kPostureGain * J_wrist.transpose() * (*wrist_goal - wrist));
    }
    for (int j = 0; j < kArmJointCount; ++j) q[j] = std::clamp(q[j] + dq[j], g.min_rad[j], g.max_rad[j]);
  }
  return q;
}

}  // namespace

ArmAngles SolveReach(const ArmGeometry& g, ArmSide side, const Eigen::Vector3d& p_Torso, const ArmAngles& start,
                     double* error_m, ReachPosture posture) {
  const Joints joints = JointsOf(g, side);
  ArmAngles q = start;
  for (int j = 0; j < kArmJointCount; ++j) q[j] = std::clamp(q[j], g.min_rad[j], g.max_rad[j]);
  q = Reach(g, joints, p_Torso, q, 200, nullptr);
  double error = (p_Torso - FlipperTip(g, side, q)).norm();
  if (posture == ReachPosture::kWristRaised) {
    const Eigen::Vector3d wrist_goal = p_Torso + Eigen::Vector3d(0, 0, g.flipper_m);  // the flipper hanging
    constexpr int kPostureSteps = 10;  // the bounded step
    const ArmAngles raised =
        Reach(g, joints, p_Torso, Reach(g, joints, p_Torso, q, kPostureSteps, &wrist_goal), 50, nullptr);
    const double raised_error = (p_Torso - FlipperTip(g, side, raised)).norm();
    // Joint limits can leave the shaped posture short of the tip: then the plain one.
    if (raised_error <= std::max(error, 1e-3)) {
      q = raised;
      error = raised_error;
    }
  }
  if (error_m != nullptr) *error_m = error;
  return q;
}

}  // namespace gazed::tracking
