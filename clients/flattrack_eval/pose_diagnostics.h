#pragma once

#include <array>
#include <ostream>
#include <string>
#include <vector>

#include "clients/flattrack_eval/tracker_runs.h"
#include "headpose/head_pose.h"

namespace gazed::flattrack_eval {

/// The error of a tracker's first pose against the truth at that frame, not re-based: it is
/// what the re-based protocol and every client take as "facing me", so an error here
/// stays in every later frame. Summed over sequences.
class FirstPoseErrors {
 public:
  /// `truth` per frame of `run`.
  void Add(const TrackerRun& run, const std::vector<headpose::EulerDeg>& truth);
  /// "yaw Y, pitch P, roll R, mean M deg, at frame F on average (N of S sequences)".
  std::string Summary() const;

 private:
  int sequences_ = 0, posed_ = 0;
  double frame_sum_ = 0;
  std::array<double, 3> abs_sum_{};
};

/// Re-based error against the tracker's own confidence, over the frames with a pose of its
/// own: if confidence means something, the error falls as it rises.
class ErrorByConfidence {
 public:
  explicit ErrorByConfidence(int bins = 4);
  void Add(const TrackerRun& run, const std::vector<headpose::EulerDeg>& truth);
  /// One line per bin: its range, frames, mean error per axis and their mean.
  void Print(std::ostream& out) const;

 private:
  struct Bin {
    long frames = 0;
    std::array<double, 3> abs_sum{};
  };
  std::vector<Bin> bins_;
};

}  // namespace gazed::flattrack_eval
