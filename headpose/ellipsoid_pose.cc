#include "headpose/ellipsoid_pose.h"

#include <algorithm>
#include <cmath>

#include <ceres/ceres.h>
#include <Eigen/Geometry>

#include "common/option_checks.h"
#include "common/units.h"

namespace gazed::headpose {

bool EllipsoidHead::IsValid(std::string* error) const {
  OptionChecks check;
  check.Positive("a", a);
  check.Positive("b", b);
  check.Positive("c", c);
  check.FiniteAll("bridge", {bridge.x, bridge.y});
  return check.Done(error);
}
namespace {

// Integral of the support distance hypot(p cos x, q sin x) from 0 to t (Simpson's rule).
double Support(double p, double q, double t) {
  constexpr int kSteps = 16;
  auto h = [&](double x) { return std::hypot(p * std::cos(x), q * std::sin(x)); };
  const double step = t / kSteps;
  double sum = h(0) + h(t);
  for (int i = 1; i < kSteps; ++i) sum += (i % 2 ? 4 : 2) * h(i * step);
  return sum * step / 3;
}

// Angle t with Support(p, q, t) = length (Newton; the integral is monotonic).
double InverseSupport(double p, double q, double length) {
  double t = length / p;
  for (int i = 0; i < 8; ++i) t -= (Support(p, q, t) - length) / std::hypot(p * std::cos(t), q * std::sin(t));
  return t;
}

Eigen::Vector3d NormalAt(double phi, double lambda) {
  return {std::sin(phi) * std::cos(lambda), std::sin(lambda), -std::cos(phi) * std::cos(lambda)};
}

// The surface's x direction at the normal's angles: horizontal, perpendicular to it.
Eigen::Vector3d TangentAt(double phi) { return {std::cos(phi), 0, std::sin(phi)}; }

// Image direction of the 3D direction `t` at a point along `ray` (perspective).
template <typename T>
void ImageDirection(const T* t, const Eigen::Vector3d& ray, T* g) {
  g[0] = t[0] - T(ray.x() / ray.z()) * t[2];
  g[1] = t[1] - T(ray.y() / ray.z()) * t[2];
}

template <typename T>
void Rotate(const T* e, const Eigen::Vector3d& x, T* out) {
  using std::cos, std::sin;
  const T cy = cos(e[0]), sy = sin(e[0]), cp = cos(e[1]), sp = sin(e[1]), cr = cos(e[2]), sr = sin(e[2]);
  // Rz(roll), then Rx(pitch), then Ry(yaw).
  const T x1 = cr * x.x() - sr * x.y(), y1 = sr * x.x() + cr * x.y(), z1 = T(x.z());
  const T y2 = cp * y1 - sp * z1, z2 = sp * y1 + cp * z1;
  out[0] = cy * x1 + sy * z2;
  out[1] = y2;
  out[2] = -sy * x1 + cy * z2;
}

struct FacingResidual {
  Eigen::Vector3d normal, tangent, ray;
  double theta;
  template <typename T>
  bool operator()(const T* e, T* r) const {
    T n[3], t[3], g[2];
    Rotate(e, normal, n);
    Rotate(e, tangent, t);
    for (int i = 0; i < 3; ++i) r[i] = n[i] + T(ray[i]);
    ImageDirection(t, ray, g);
    const T norm = ceres::sqrt(g[0] * g[0] + g[1] * g[1] + T(1e-12));
    r[3] = (g[0] * T(std::sin(theta)) - g[1] * T(std::cos(theta))) / norm;
    return true;
  }
};

}  // namespace

cv::Point2d SurfaceFromAngles(const EllipsoidHead& head, double phi, double lambda) {
  return {Support(head.c, head.a, phi) / head.a, Support(head.c, head.b, lambda) / head.a};
}

cv::Point2d AnglesFromSurface(const EllipsoidHead& head, const cv::Point2d& s) {
  return {InverseSupport(head.c, head.a, s.x * head.a), InverseSupport(head.c, head.b, s.y * head.a)};
}

Eigen::Vector3d PointFromSurface(const EllipsoidHead& head, const cv::Point2d& s) {
  const cv::Point2d angles = AnglesFromSurface(head, s);
  const Eigen::Vector3d n = NormalAt(angles.x, angles.y);
  const Eigen::Vector3d p(head.a * head.a * n.x(), head.b * head.b * n.y(), head.c * head.c * n.z());
  return p / Eigen::Vector3d(head.a * n.x(), head.b * n.y(), head.c * n.z()).norm();
}

FlatTrackView ViewFromEuler(const EllipsoidHead& head, const EulerDeg& euler, const Eigen::Vector3d& ray) {
  const Eigen::Matrix3d r = RotationFromEuler(euler);
  const Eigen::Vector3d m = -(r.transpose() * ray);  // the normal that faces the camera
  const double lambda = std::asin(std::clamp(m.y(), -1.0, 1.0));
  const double phi = std::atan2(m.x(), -m.z());
  const Eigen::Vector3d t = r * TangentAt(phi);
  double g[2];
  ImageDirection(t.data(), ray, g);
  return {SurfaceFromAngles(head, phi, lambda), std::atan2(g[1], g[0])};
}

EulerDeg EulerFromView(const EllipsoidHead& head, const FlatTrackView& view, const Eigen::Vector3d& ray) {
  const cv::Point2d angles = AnglesFromSurface(head, view.s);
  auto* cost = new ceres::AutoDiffCostFunction<FacingResidual, 4, 3>(
      new FacingResidual{NormalAt(angles.x, angles.y), TangentAt(angles.x), ray, view.theta});
  double e[3] = {angles.x + std::atan2(ray.x(), ray.z()), -angles.y - std::atan2(ray.y(), ray.z()), view.theta};
  ceres::Problem problem;
  problem.AddResidualBlock(cost, nullptr, e);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 30;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  return {Deg(e[0]), Deg(e[1]), Deg(std::remainder(e[2], 2 * M_PI))};
}

}  // namespace gazed::headpose
