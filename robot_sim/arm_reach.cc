// Arm inverse kinematics for reaching: damped least squares on the flipper tip.
#include "robot_sim/sim_world_impl.h"

namespace gazed::sim {

std::array<double, kArmJointCount> SimWorld::SolveArmReach(Arm arm,
                                                           const Eigen::Vector3d& target_W) const {
  const std::vector<ArmActuator>& joints = impl_->arms[static_cast<int>(arm)];
  const SimTK::MobilizedBody& flipper = impl_->flippers[static_cast<int>(arm)];
  SimTK::State s = impl_->state();  // a scratch copy: the world does not move
  const SimTK::Vec3 target(target_W.x(), target_W.y(), target_W.z());
  constexpr double kDamping = 0.05;
  for (int iteration = 0; iteration < 200; ++iteration) {
    impl_->system.realize(s, SimTK::Stage::Position);
    const SimTK::Vec3 error = target - flipper.findStationLocationInGround(s, kFlipperTip);
    if (error.norm() < 1e-4) break;
    SimTK::Matrix J;
    impl_->matter.calcStationJacobian(s, flipper.getMobilizedBodyIndex(), kFlipperTip, J);
    Eigen::Matrix<double, 3, kArmJointCount> J_arm;
    for (int j = 0; j < kArmJointCount; ++j) {
      const int u = joints[j].body.getFirstUIndex(s);
      for (int r = 0; r < 3; ++r) J_arm(r, j) = J(r, u);
    }
    const Eigen::Vector3d e(error[0], error[1], error[2]);
    const Eigen::Matrix3d A = J_arm * J_arm.transpose() + kDamping * kDamping * Eigen::Matrix3d::Identity();
    const Eigen::Matrix<double, kArmJointCount, 1> dq = J_arm.transpose() * A.ldlt().solve(e);
    for (int j = 0; j < kArmJointCount; ++j) {
      const SeaJoint::Options& p = joints[j].sea.options();
      joints[j].body.setOneQ(s, 0, std::clamp(joints[j].body.getOneQ(s, 0) + dq[j], p.min_rad, p.max_rad));
    }
  }
  std::array<double, kArmJointCount> q{};
  for (int j = 0; j < kArmJointCount; ++j) q[j] = joints[j].body.getOneQ(s, 0);
  return q;
}

}  // namespace gazed::sim
