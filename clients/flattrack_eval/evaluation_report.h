#pragma once

#include <ostream>
#include <string>
#include <vector>

namespace gazed::flattrack_eval {

struct EvaluationOptions {
  std::string data_dir;
  std::string out_dir;
  std::vector<std::string> sequences;  ///< empty: all in data_dir
  int loop_iterations = 1;             ///< > 1: the forward-and-back stability run
  bool reinitialise = true;            ///< flat-track re-initialises on frontal detections
  double focal_px = 343.1;
  bool run_flat_track = false;
  bool run_landmarks = false;
};

/// Evaluates the chosen trackers on every sequence: prints the table to `out`, writes
/// OUT/summary.csv, OUT/NAME.csv (per frame), OUT/NAME_pose.png (estimates against truth)
/// and OUT/NAME_frames.png (tracked frames drawn). Returns the exit code: 0.
/// @throws std::runtime_error for an unreadable dataset or output directory.
int RunEvaluation(const EvaluationOptions& options, std::ostream& out);

}  // namespace gazed::flattrack_eval
