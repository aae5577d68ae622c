#include "headpose/pose_evaluation.h"

#include <cmath>
#include <stdexcept>

namespace gazed::headpose {

std::vector<EulerDeg> RebaseToFirst(const std::vector<EulerDeg>& poses) {
  return poses.empty() ? std::vector<EulerDeg>{} : RebaseTo(poses, 0);
}

std::vector<EulerDeg> RebaseTo(const std::vector<EulerDeg>& poses, size_t zero) {
  const Eigen::Matrix3d zero_inverse = RotationFromEuler(poses.at(zero)).transpose();
  std::vector<EulerDeg> out;
  out.reserve(poses.size());
  for (const EulerDeg& pose : poses) out.push_back(EulerFromRotation(zero_inverse * RotationFromEuler(pose)));
  return out;
}

AxisErrors EvaluatePoses(const std::vector<EulerDeg>& estimate, const std::vector<EulerDeg>& truth) {
  return EvaluatePoses(estimate, truth, 0, truth.size());
}

std::vector<std::array<double, 3>> FrameErrors(const std::vector<EulerDeg>& estimate, const std::vector<EulerDeg>& truth) {
  if (estimate.size() != truth.size() || estimate.empty())
    throw std::invalid_argument("scoring poses: " + std::to_string(estimate.size()) + " estimates for " +
                                std::to_string(truth.size()) + " ground-truth frames");
  const std::vector<EulerDeg> e = RebaseToFirst(estimate), t = RebaseToFirst(truth);
  std::vector<std::array<double, 3>> out;
  out.reserve(e.size());
  for (size_t i = 0; i < e.size(); ++i)
    out.push_back({std::abs(e[i].yaw - t[i].yaw), std::abs(e[i].pitch - t[i].pitch), std::abs(e[i].roll - t[i].roll)});
  return out;
}

AxisErrors EvaluatePoses(const std::vector<EulerDeg>& estimate, const std::vector<EulerDeg>& truth, size_t begin,
                         size_t end) {
  const std::vector<std::array<double, 3>> errors = FrameErrors(estimate, truth);
  if (begin >= end || end > truth.size())
    throw std::invalid_argument("scoring poses: frames [" + std::to_string(begin) + ", " + std::to_string(end) +
                                ") of " + std::to_string(truth.size()));
  ErrorAccumulator sum;
  AxisErrors one;
  one.frames = 1;
  for (size_t i = begin; i < end; ++i) {
    for (int a = 0; a < 3; ++a) one.mae[a] = one.rms[a] = errors[i][static_cast<size_t>(a)];
    sum.Add(one);
  }
  return sum.Total();
}

void ErrorAccumulator::Add(const AxisErrors& sequence) {
  for (int a = 0; a < 3; ++a) {
    sum_abs_[a] += sequence.mae[a] * sequence.frames;
    sum_sq_[a] += sequence.rms[a] * sequence.rms[a] * sequence.frames;
  }
  frames_ += sequence.frames;
}

AxisErrors ErrorAccumulator::Total() const {
  AxisErrors total;
  total.frames = frames_;
  if (frames_ == 0) return total;
  for (int a = 0; a < 3; ++a) {
    total.mae[a] = sum_abs_[a] / frames_;
    total.rms[a] = std::sqrt(sum_sq_[a] / frames_);
  }
  return total;
}

std::vector<int> LoopedFrameOrder(int frames, int iterations) {
  if (frames < 2 || iterations < 1)
    throw std::invalid_argument("LoopedFrameOrder: need at least 2 frames and 1 iteration");
  std::vector<int> order;
  for (int i = 0; i < frames; ++i) order.push_back(i);
  for (int k = 1; k < 2 * iterations; ++k) {
    if (k % 2 == 1)
      for (int i = frames - 2; i >= 0; --i) order.push_back(i);
    else
      for (int i = 1; i < frames; ++i) order.push_back(i);
  }
  return order;
}

std::vector<std::pair<size_t, size_t>> LoopIterationSpans(int frames, int iterations) {
  LoopedFrameOrder(frames, iterations);  // the same argument checks
  const auto n = static_cast<size_t>(frames);
  // Leg 0 plays n frames; every later leg n - 1 (the turning frame is not repeated).
  auto leg_start = [n](size_t leg) { return leg == 0 ? 0 : n + (leg - 1) * (n - 1); };
  std::vector<std::pair<size_t, size_t>> spans;
  for (size_t k = 0; k < static_cast<size_t>(iterations); ++k) spans.emplace_back(leg_start(2 * k), leg_start(2 * k + 2));
  return spans;
}

}  // namespace gazed::headpose
