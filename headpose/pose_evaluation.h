#pragma once

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "headpose/head_pose.h"

namespace gazed::headpose {

/// Per-axis errors in degrees, index 0 yaw, 1 pitch, 2 roll.
struct AxisErrors {
  std::array<double, 3> mae{};  ///< mean absolute error
  std::array<double, 3> rms{};  ///< root mean square error
  int frames = 0;
  double MeanMae() const { return (mae[0] + mae[1] + mae[2]) / 3; }
};

/// Poses re-based to the first frame, as the best public BU evaluations do: each pose
/// becomes R_0^T R_t, so a tracker is not charged for what it takes as frontal.
std::vector<EulerDeg> RebaseToFirst(const std::vector<EulerDeg>& poses);
/// The same, re-based to frame `zero` (< poses.size()) instead.
std::vector<EulerDeg> RebaseTo(const std::vector<EulerDeg>& poses, size_t zero);

/// |estimate - truth| per frame and axis (yaw, pitch, roll), both re-based to their first
/// frame. @throws std::invalid_argument if the lengths differ or are zero.
std::vector<std::array<double, 3>> FrameErrors(const std::vector<EulerDeg>& estimate, const std::vector<EulerDeg>& truth);

/// Errors of `estimate` against `truth` frame by frame, both re-based to their first
/// frame. @throws std::invalid_argument if the lengths differ or are zero.
AxisErrors EvaluatePoses(const std::vector<EulerDeg>& estimate, const std::vector<EulerDeg>& truth);

/// The same, scoring frames [begin, end) only (still re-based to frame 0): one iteration
/// of a looped run. @throws std::invalid_argument also for an empty or out-of-range span.
AxisErrors EvaluatePoses(const std::vector<EulerDeg>& estimate, const std::vector<EulerDeg>& truth, size_t begin,
                         size_t end);

/// Accumulates squared and absolute errors over many sequences for an overall figure
/// (every frame weighs the same, as in the published tables).
class ErrorAccumulator {
 public:
  void Add(const AxisErrors& sequence);
  AxisErrors Total() const;

 private:
  std::array<double, 3> sum_abs_{}, sum_sq_{};
  int frames_ = 0;
};

/// The thesis' stability test (8.7.2): frame indices of a sequence of `frames` played
/// forward, then back, `iterations` times, as one run: 0..n-1, n-2..0, 1..n-1, ...
std::vector<int> LoopedFrameOrder(int frames, int iterations);

/// [begin, end) of each iteration (one forward and one backward pass) in that order.
std::vector<std::pair<size_t, size_t>> LoopIterationSpans(int frames, int iterations);

}  // namespace gazed::headpose
