#include "clients/flattrack_eval/pose_agreement.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "headpose/pose_evaluation.h"

namespace gazed::flattrack_eval {

PoseAgreement ComparePoses(const std::vector<headpose::EulerDeg>& a, const std::vector<bool>& a_valid,
                           const std::vector<headpose::EulerDeg>& b, const std::vector<bool>& b_valid,
                           const headpose::EulerDeg& floor) {
  if (a_valid.size() != a.size() || b.size() != a.size() || b_valid.size() != a.size()) {
    throw std::invalid_argument("ComparePoses: " + std::to_string(a.size()) + " and " + std::to_string(b.size()) +
                                " poses with " + std::to_string(a_valid.size()) + " and " +
                                std::to_string(b_valid.size()) + " flags: the lengths must agree");
  }
  PoseAgreement out;
  size_t zero = 0;
  while (zero < a.size() && !(a_valid[zero] && b_valid[zero])) ++zero;
  if (zero == a.size()) return out;
  out.a = headpose::RebaseTo(a, zero);
  out.b = headpose::RebaseTo(b, zero);
  for (size_t i = zero; i < a.size(); ++i) {
    if (!a_valid[i] || !b_valid[i]) continue;
    const std::array<double, 3> d{std::abs(out.a[i].yaw - out.b[i].yaw), std::abs(out.a[i].pitch - out.b[i].pitch),
                                  std::abs(out.a[i].roll - out.b[i].roll)};
    for (int k = 0; k < 3; ++k) out.mean_abs[k] += d[k];
    out.within += d[0] <= floor.yaw && d[1] <= floor.pitch && d[2] <= floor.roll;
    ++out.both;
  }
  for (double& m : out.mean_abs) m /= out.both;
  return out;
}

}  // namespace gazed::flattrack_eval
