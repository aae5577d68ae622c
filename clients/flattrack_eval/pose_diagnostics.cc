#include "clients/flattrack_eval/pose_diagnostics.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "headpose/pose_evaluation.h"

namespace gazed::flattrack_eval {

void FirstPoseErrors::Add(const TrackerRun& run, const std::vector<headpose::EulerDeg>& truth) {
  ++sequences_;
  const auto first = std::find(run.valid.begin(), run.valid.end(), true);
  if (first == run.valid.end()) return;
  const auto i = static_cast<size_t>(first - run.valid.begin());
  const headpose::EulerDeg& e = run.poses.at(i);
  const headpose::EulerDeg& t = truth.at(i);
  abs_sum_[0] += std::abs(e.yaw - t.yaw);
  abs_sum_[1] += std::abs(e.pitch - t.pitch);
  abs_sum_[2] += std::abs(e.roll - t.roll);
  frame_sum_ += static_cast<double>(i);
  ++posed_;
}

std::string FirstPoseErrors::Summary() const {
  std::ostringstream s;
  s << std::fixed << std::setprecision(2);
  if (posed_ == 0) {
    s << "no pose in any of " << sequences_ << " sequences";
    return s.str();
  }
  const double n = posed_;
  s << "yaw " << abs_sum_[0] / n << ", pitch " << abs_sum_[1] / n << ", roll " << abs_sum_[2] / n << ", mean "
    << (abs_sum_[0] + abs_sum_[1] + abs_sum_[2]) / (3 * n) << " deg, at frame " << std::setprecision(1)
    << frame_sum_ / n << " on average (" << posed_ << " of " << sequences_ << " sequences)";
  return s.str();
}

ErrorByConfidence::ErrorByConfidence(int bins) : bins_(static_cast<size_t>(std::max(1, bins))) {}

void ErrorByConfidence::Add(const TrackerRun& run, const std::vector<headpose::EulerDeg>& truth) {
  const std::vector<std::array<double, 3>> errors = headpose::FrameErrors(run.poses, truth);
  for (size_t i = 0; i < errors.size(); ++i) {
    if (!run.valid[i]) continue;
    const double c = std::clamp(run.confidence.at(i), 0.0, 1.0);
    Bin& bin = bins_[std::min(bins_.size() - 1, static_cast<size_t>(c * static_cast<double>(bins_.size())))];
    ++bin.frames;
    for (size_t a = 0; a < 3; ++a) bin.abs_sum[a] += errors[i][a];
  }
}

void ErrorByConfidence::Print(std::ostream& out) const {
  const double width = 1.0 / static_cast<double>(bins_.size());
  for (size_t b = 0; b < bins_.size(); ++b) {
    const Bin& bin = bins_[b];
    out << std::fixed << std::setprecision(2) << "  [" << width * static_cast<double>(b) << ", "
        << width * static_cast<double>(b + 1) << (b + 1 == bins_.size() ? "]" : ")") << std::setw(8) << bin.frames
        << " frames";
    if (bin.frames > 0) {
      const double n = static_cast<double>(bin.frames);
      out << ": yaw " << bin.abs_sum[0] / n << ", pitch " << bin.abs_sum[1] / n << ", roll " << bin.abs_sum[2] / n
          << ", mean " << (bin.abs_sum[0] + bin.abs_sum[1] + bin.abs_sum[2]) / (3 * n) << " deg";
    }
    out << "\n";
  }
}

}  // namespace gazed::flattrack_eval
