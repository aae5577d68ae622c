#include "tracking/head_geometry.h"

#include <cmath>

#include "common/option_checks.h"

namespace gazed::tracking {

bool HeadGeometry::IsValid(std::string* error) const {
  OptionChecks check;
  check.Finite("neck_pan_at", neck_pan_at);
  check.Finite("neck_tilt_at", neck_tilt_at);
  check.Finite("head_tilt_at", head_tilt_at);
  check.Finite("head_roll_at", head_roll_at);
  check.Finite("eye_tilt_at", eye_tilt_at);
  check.Finite("left_eye_pan_at", left_eye_pan_at);
  return check.Done(error);
}

namespace {

Eigen::Isometry3d Link(const Eigen::Vector3d& at, const Eigen::Vector3d& axis, double angle) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translate(at);
  X.rotate(Eigen::AngleAxisd(angle, axis));
  return X;
}

Eigen::Isometry3d X_TorsoEyeTilt(const HeadGeometry& g, const JointAngles& q) {
  return X_TorsoHead(g, q) * Link(g.eye_tilt_at, Eigen::Vector3d::UnitY(), At(q, Joint::kEyeTilt));
}

Eigen::Vector3d EyePanAt(const HeadGeometry& g, Side side) {
  Eigen::Vector3d at = g.left_eye_pan_at;
  if (side == Side::kRight) at.y() = -at.y();
  return at;
}

}  // namespace

Eigen::Isometry3d X_TorsoHead(const HeadGeometry& g, const JointAngles& q) {
  const Eigen::Vector3d kY = Eigen::Vector3d::UnitY();
  return Link(g.neck_pan_at, Eigen::Vector3d::UnitZ(), At(q, Joint::kNeckPan)) *
         Link(g.neck_tilt_at, kY, At(q, Joint::kNeckTilt)) * Link(g.head_tilt_at, kY, At(q, Joint::kHeadTilt)) *
         Link(g.head_roll_at, Eigen::Vector3d::UnitX(), At(q, Joint::kHeadRoll));
}

Eigen::Isometry3d X_TorsoEye(const HeadGeometry& g, const JointAngles& q, Side side) {
  const double pan = At(q, side == Side::kLeft ? Joint::kLeftEyePan : Joint::kRightEyePan);
  // Eye link: x along the gaze, y left, z up; optical frame: z along the gaze, x right, y down.
  Eigen::Matrix3d R_EyeOptical;
  R_EyeOptical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  Eigen::Isometry3d X_EyeOptical = Eigen::Isometry3d::Identity();
  X_EyeOptical.linear() = R_EyeOptical;
  return X_TorsoEyeTilt(g, q) * Link(EyePanAt(g, side), Eigen::Vector3d::UnitZ(), pan) * X_EyeOptical;
}

EyeAngles FixateEyes(const HeadGeometry& g, const JointAngles& q, const Eigen::Vector3d& p_Torso) {
  JointAngles untilted = q;
  At(untilted, Joint::kEyeTilt) = 0;
  // Both pan axes lie in the tilt link's z = 0 plane, so one tilt puts the point in both.
  const Eigen::Vector3d p = X_TorsoEyeTilt(g, untilted).inverse() * p_Torso;
  EyeAngles eyes;
  eyes.tilt = std::atan2(-p.z(), p.x());
  const Eigen::Vector3d p_Tilt = Eigen::AngleAxisd(-eyes.tilt, Eigen::Vector3d::UnitY()) * p;
  const Eigen::Vector3d l = p_Tilt - EyePanAt(g, Side::kLeft), r = p_Tilt - EyePanAt(g, Side::kRight);
  eyes.left_pan = std::atan2(l.y(), l.x());
  eyes.right_pan = std::atan2(r.y(), r.x());
  return eyes;
}

namespace {

// Aims the point between the eyes at the target from `x`: passes of the pan and tilt that
// zero the eyes' angles. Returns how far off the last pass left them, rad.
double AimNeck(const HeadGeometry& g, JointAngles& x, const Eigen::Vector3d& p_Torso) {
  EyeAngles eyes{};
  for (int pass = 0; pass < 8; ++pass) {
    eyes = FixateEyes(g, x, p_Torso);
    At(x, Joint::kNeckPan) += 0.5 * (eyes.left_pan + eyes.right_pan);
    At(x, Joint::kNeckTilt) += eyes.tilt;
  }
  return std::abs(0.5 * (eyes.left_pan + eyes.right_pan)) + std::abs(eyes.tilt);
}

}  // namespace

std::array<double, 2> OrientNeck(const HeadGeometry& g, const JointAngles& q, const Eigen::Vector3d& p_Torso) {
  constexpr double kAimedRad = 1e-3;
  JointAngles x = q;
  At(x, Joint::kEyeTilt) = At(x, Joint::kLeftEyePan) = At(x, Joint::kRightEyePan) = 0;
  const JointAngles start = x;
  if (AimNeck(g, x, p_Torso) > kAimedRad || std::abs(At(x, Joint::kNeckTilt)) > M_PI / 2) {
    // From a head turned far the other way the eyes' angles pass 90 deg and the passes
    // miss the target or aim the head over backwards: start again panned towards it.
    x = start;
    At(x, Joint::kNeckPan) = std::atan2(p_Torso.y(), p_Torso.x());
    AimNeck(g, x, p_Torso);
  }
  return {At(x, Joint::kNeckPan), At(x, Joint::kNeckTilt)};
}

}  // namespace gazed::tracking
