#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace gazed::flattrack_eval {

struct EvaluationOptions {
  std::string data_dir;                ///< not empty
  std::string out_dir;                 ///< not empty
  std::vector<std::string> sequences;  ///< empty: all in data_dir; else names, none empty
  int loop_iterations = 1;             ///< > 1: the forward-and-back stability run; >= 1
  bool reinitialise = true;            ///< flat-track re-initialises on frontal detections
  double focal_px = 343.1;             ///< px, > 0
  /// The trackers to run: at least one.
  bool run_flat_track = false;
  bool run_landmarks = false;
  bool run_fused = false;  ///< headpose::FusedHeadPose

  /// True if every field is in range; else false naming each offending field, its value
  /// and its range in `error` (if not null).
  bool IsValid(std::string* error) const;
};

/// Evaluates the chosen trackers on every sequence: prints the table to `out`, writes
/// OUT/summary.csv, OUT/NAME.csv (per frame), OUT/NAME_pose.png (estimates against truth)
/// and OUT/NAME_frames.png (tracked frames drawn). Returns the exit code: 0.
/// @throws std::invalid_argument if !options.IsValid().
/// @throws std::runtime_error for an unreadable dataset or output directory.
int RunEvaluation(const EvaluationOptions& options, std::ostream& out);

}  // namespace gazed::flattrack_eval
