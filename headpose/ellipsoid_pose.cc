#include "ellipsoid_pose.h"

#include <cmath>

#include <ceres/ceres.h>
#include <Eigen/Geometry>

namespace gazed::headpose {
namespace {

constexpr double kDeg = M_PI / 180;

// Arc length of t -> (p sin t, q cos t) from 0 to t (Simpson's rule).
double Arc(double p, double q, double t) {
  constexpr int kSteps = 16;
  auto speed = [&](double x) { return std::hypot(p * std::cos(x), q * std::sin(x)); };
  const double h = t / kSteps;
  double sum = speed(0) + speed(t);
  for (int i = 1; i < kSteps; ++i) sum += (i % 2 ? 4 : 2) * speed(i * h);
  return sum * h / 3;
}

// Angle t with Arc(p, q, t) = length (Newton; the arc is monotonic).
double InverseArc(double p, double q, double length) {
  double t = length / p;
  for (int i = 0; i < 8; ++i) t -= (Arc(p, q, t) - length) / std::hypot(p * std::cos(t), q * std::sin(t));
  return t;
}

Eigen::Vector3d Point(const EllipsoidHead& h, double u, double v) {
  return {h.a * std::sin(u) * std::cos(v), h.b * std::sin(v), -h.c * std::cos(u) * std::cos(v)};
}

Eigen::Vector3d Normal(const EllipsoidHead& h, const Eigen::Vector3d& p) {
  return Eigen::Vector3d(p.x() / (h.a * h.a), p.y() / (h.b * h.b), p.z() / (h.c * h.c)).normalized();
}

Eigen::Vector3d TangentU(const EllipsoidHead& h, double u, double v) {
  return Eigen::Vector3d(h.a * std::cos(u) * std::cos(v), 0, h.c * std::sin(u) * std::cos(v)).normalized();
}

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

cv::Point2d SurfaceFromAngles(const EllipsoidHead& head, double u, double v) {
  return {Arc(head.a, head.c, u) / head.a, Arc(head.b, head.c, v) / head.a};
}

cv::Point2d AnglesFromSurface(const EllipsoidHead& head, const cv::Point2d& s) {
  return {InverseArc(head.a, head.c, s.x * head.a), InverseArc(head.b, head.c, s.y * head.a)};
}

Eigen::Vector3d PointFromSurface(const EllipsoidHead& head, const cv::Point2d& s) {
  const cv::Point2d uv = AnglesFromSurface(head, s);
  return Point(head, uv.x, uv.y);
}

FlatTrackView ViewFromEuler(const EllipsoidHead& head, const EulerDeg& euler, const Eigen::Vector3d& ray) {
  const Eigen::Matrix3d r = RotationFromEuler(euler);
  // The point whose normal is -R^T ray: P = (a^2 m_x, b^2 m_y, c^2 m_z) / |(a m_x, b m_y, c m_z)|.
  const Eigen::Vector3d m = -(r.transpose() * ray);
  const Eigen::Vector3d p =
      Eigen::Vector3d(head.a * head.a * m.x(), head.b * head.b * m.y(), head.c * head.c * m.z()) /
      Eigen::Vector3d(head.a * m.x(), head.b * m.y(), head.c * m.z()).norm();
  const double v = std::atan2(p.y() / head.b, std::hypot(p.x() / head.a, p.z() / head.c));
  const double u = std::atan2(p.x() / head.a, -p.z() / head.c);
  const Eigen::Vector3d t = r * TangentU(head, u, v);
  double g[2];
  ImageDirection(t.data(), ray, g);
  return {SurfaceFromAngles(head, u, v), std::atan2(g[1], g[0])};
}

EulerDeg EulerFromView(const EllipsoidHead& head, const FlatTrackView& view, const Eigen::Vector3d& ray) {
  const cv::Point2d uv = AnglesFromSurface(head, view.s);
  const Eigen::Vector3d p = Point(head, uv.x, uv.y);
  auto* cost = new ceres::AutoDiffCostFunction<FacingResidual, 4, 3>(
      new FacingResidual{Normal(head, p), TangentU(head, uv.x, uv.y), ray, view.theta});
  double e[3] = {uv.x + std::atan2(ray.x(), ray.z()), -uv.y - std::atan2(ray.y(), ray.z()), view.theta};
  ceres::Problem problem;
  problem.AddResidualBlock(cost, nullptr, e);
  ceres::Solver::Options options;
  options.linear_solver_type = ceres::DENSE_QR;
  options.max_num_iterations = 30;
  options.logging_type = ceres::SILENT;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  return {e[0] / kDeg, e[1] / kDeg, std::remainder(e[2], 2 * M_PI) / kDeg};
}

}  // namespace gazed::headpose
