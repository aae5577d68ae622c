#include "clients/flattrack_eval/evaluation_report.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <memory>
#include <numeric>
#include <sstream>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "clients/flattrack_eval/pose_diagnostics.h"
#include "clients/flattrack_eval/pose_plot.h"
#include "clients/flattrack_eval/tracker_runs.h"
#include "clients/tools/progress_bar.h"
#include "common/option_checks.h"
#include "headpose/bu_dataset.h"
#include "headpose/pose_evaluation.h"

namespace gazed::flattrack_eval {
namespace {

using headpose::AxisErrors;
using headpose::EulerDeg;

/// One tracker's figures over the whole dataset.
struct TrackerTotals {
  std::string name;
  cv::Scalar colour;
  headpose::ErrorAccumulator errors;
  double seconds = 0;
  long frames = 0;
  long valid = 0;
  int reinitialisations = 0;
  std::vector<headpose::ErrorAccumulator> per_iteration;
  FirstPoseErrors first_pose;
  ErrorByConfidence by_confidence;
};

std::vector<headpose::BuSequence> ChosenSequences(const EvaluationOptions& options) {
  std::vector<headpose::BuSequence> all = headpose::ListBuSequences(options.data_dir);
  if (options.sequences.empty()) return all;
  std::vector<headpose::BuSequence> chosen;
  for (const std::string& name : options.sequences) {
    const auto it = std::find_if(all.begin(), all.end(), [&](const auto& s) { return s.name == name; });
    if (it == all.end()) throw std::runtime_error("no sequence '" + name + "' in '" + options.data_dir + "'");
    chosen.push_back(*it);
  }
  return chosen;
}

constexpr int kNameWidth = 10, kCellWidth = 7;  // the sequence column, and every figure's

// " |" and a tracker's figures: the mean absolute error per axis and their mean, the valid
// frames and the re-initialisations.
std::string Cells(const AxisErrors& e, double valid_fraction, long reinitialisations) {
  std::ostringstream s;
  s << " |" << std::fixed << std::setprecision(2);
  for (double error : {e.mae[0], e.mae[1], e.mae[2], e.MeanMae()}) s << std::setw(kCellWidth) << error;
  s << std::setw(kCellWidth - 1) << std::lround(100 * valid_fraction) << '%' << std::setw(kCellWidth)
    << reinitialisations;
  return s.str();
}

// The two lines over the Cells: the trackers' names, then each column's.
void PrintHeader(std::ostream& out, const std::vector<TrackerTotals>& totals) {
  out << std::setw(kNameWidth) << "";
  for (size_t k = 0; k < totals.size(); ++k)
    out << " | " << std::left << std::setw(k + 1 < totals.size() ? 6 * kCellWidth - 1 : 0) << totals[k].name
        << std::right;
  out << "\n" << std::left << std::setw(kNameWidth) << "sequence" << std::right;
  for (size_t k = 0; k < totals.size(); ++k) {
    out << " |";
    for (const char* column : {"yaw", "pitch", "roll", "mean", "valid", "reinit"}) out << std::setw(kCellWidth) << column;
  }
  out << "\n";
}

std::vector<double> Axis(const std::vector<EulerDeg>& poses, int axis) {
  std::vector<double> out;
  for (const EulerDeg& p : poses) out.push_back(axis == 0 ? p.yaw : axis == 1 ? p.pitch : p.roll);
  return out;
}

void WriteImage(const std::string& path, const cv::Mat& image) {
  if (!cv::imwrite(path, image)) throw std::runtime_error("cannot write '" + path + "'");
}

/// Tracked frames, a row per tracker, BGR for imwrite.
cv::Mat SnapshotSheet(const std::vector<const TrackerRun*>& runs) {
  std::vector<cv::Mat> rows;
  for (const TrackerRun* run : runs) {
    if (run->snapshots.empty()) continue;
    cv::Mat row;
    cv::hconcat(run->snapshots, row);
    rows.push_back(row);
  }
  cv::Mat sheet;
  if (!rows.empty()) cv::vconcat(rows, sheet);
  if (!sheet.empty()) cv::cvtColor(sheet, sheet, cv::COLOR_RGB2BGR);  // imwrite takes OpenCV's order
  return sheet;
}

}  // namespace

bool EvaluationOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.Require(!data_dir.empty(), "data_dir", "''", "a directory");
  check.Require(!out_dir.empty(), "out_dir", "''", "a directory");
  for (const std::string& name : sequences) check.Require(!name.empty(), "sequences", "''", "a sequence name");
  check.AtLeast("loop_iterations", loop_iterations, 1);
  check.Positive("focal_px", focal_px);
  if (!run_flat_track && !run_landmarks && !run_fused)
    check.Add("run_flat_track, run_landmarks and run_fused are all false: no tracker to run");
  return check.Done(error);  // reinitialise: either way
}

int RunEvaluation(const EvaluationOptions& options, std::ostream& out) {
  namespace fs = std::filesystem;
  if (std::string error; !options.IsValid(&error)) throw std::invalid_argument("evaluation options: " + error);
  const std::vector<headpose::BuSequence> sequences = ChosenSequences(options);
  fs::create_directories(options.out_dir);  // once the dataset is known to be there

  headpose::FlatTrackOptions flat_params;
  flat_params.focal_px = options.focal_px;
  flat_params.reinitialise = options.reinitialise;
  headpose::LandmarkBaselineOptions landmark_params;
  landmark_params.focal_px = options.focal_px;

  std::vector<TrackerTotals> totals;
  if (options.run_flat_track) totals.push_back({"flat-track", cv::Scalar(200, 80, 0), {}, 0, 0, 0, 0, {}, {}, ErrorByConfidence(4)});
  if (options.run_landmarks) totals.push_back({"landmarks", cv::Scalar(0, 0, 220), {}, 0, 0, 0, 0, {}, {}, ErrorByConfidence(4)});
  if (options.run_fused) totals.push_back({"fused", cv::Scalar(0, 160, 0), {}, 0, 0, 0, 0, {}, {}, ErrorByConfidence(4)});
  headpose::FusedHeadPoseOptions fused_params;
  fused_params.flat_track = flat_params;
  fused_params.landmarks = landmark_params;
  for (TrackerTotals& t : totals) t.per_iteration.resize(static_cast<size_t>(options.loop_iterations));

  std::ofstream summary(options.out_dir + "/summary.csv");
  summary << "sequence,tracker,frames,mae_yaw,mae_pitch,mae_roll,rms_yaw,rms_pitch,rms_roll,valid_fraction,"
             "reinitialisations,fps\n";
  out << "errors in degrees (mean absolute, re-based to frame 0); valid frames; re-initialisations\n";
  PrintHeader(out, totals);

  for (const headpose::BuSequence& sequence : sequences) {
    const std::vector<cv::Mat> frames = ReadVideo(sequence.video_path);
    const int n = static_cast<int>(frames.size());
    const std::vector<headpose::BuPoseRow> truth_rows = headpose::ReadBuTruth(sequence.truth_path, n);
    std::vector<int> order(static_cast<size_t>(n));
    std::iota(order.begin(), order.end(), 0);
    if (options.loop_iterations > 1) order = headpose::LoopedFrameOrder(n, options.loop_iterations);
    std::vector<EulerDeg> truth;
    for (int i : order) truth.push_back(truth_rows[static_cast<size_t>(i)].angles);
    const std::set<int> snapshot_at{0, n / 3, 2 * n / 3, n - 1};

    std::vector<TrackerRun> runs;
    for (const TrackerTotals& t : totals) {
      tools::ProgressBar bar(sequence.name + " " + t.name, static_cast<int>(order.size()));
      const auto progress = [&bar](int done) { bar.Update(done); };
      runs.push_back(t.name == "flat-track" ? RunFlatTrack(frames, order, flat_params, snapshot_at, progress)
                     : t.name == "landmarks"  ? RunLandmarks(frames, order, landmark_params, snapshot_at, progress)
                                              : RunFused(frames, order, fused_params, snapshot_at, progress));
      bar.Finish();
    }

    out << std::left << std::setw(kNameWidth) << sequence.name << std::right;
    std::vector<Panel> panels(3);
    for (int axis = 0; axis < 3; ++axis) {
      Panel& panel = panels[static_cast<size_t>(axis)];
      panel.axis_label = std::string(axis == 0 ? "yaw" : axis == 1 ? "pitch" : "roll") + " (deg)";
      panel.series.push_back({"truth", cv::Scalar(0, 0, 0), Axis(headpose::RebaseToFirst(truth), axis), false});
    }
    for (size_t k = 0; k < totals.size(); ++k) {
      TrackerTotals& t = totals[k];
      const TrackerRun& run = runs[k];
      const AxisErrors errors = headpose::EvaluatePoses(run.poses, truth);
      t.errors.Add(errors);
      t.seconds += run.seconds;
      t.frames += static_cast<long>(order.size());
      t.valid += std::lround(run.ValidFraction() * static_cast<double>(order.size()));
      t.reinitialisations += run.Reinitialisations();
      t.first_pose.Add(run, truth);
      t.by_confidence.Add(run, truth);
      if (options.loop_iterations > 1) {
        const auto spans = headpose::LoopIterationSpans(n, options.loop_iterations);
        for (size_t it = 0; it < spans.size(); ++it)
          t.per_iteration[it].Add(headpose::EvaluatePoses(run.poses, truth, spans[it].first, spans[it].second));
      }
      out << Cells(errors, run.ValidFraction(), run.Reinitialisations());
      summary << sequence.name << ',' << t.name << ',' << order.size() << ',' << errors.mae[0] << ',' << errors.mae[1]
              << ',' << errors.mae[2] << ',' << errors.rms[0] << ',' << errors.rms[1] << ',' << errors.rms[2] << ','
              << run.ValidFraction() << ',' << run.Reinitialisations() << ','
              << static_cast<double>(order.size()) / std::max(run.seconds, 1e-9) << '\n';
      const std::vector<EulerDeg> rebased = headpose::RebaseToFirst(run.poses);
      for (int axis = 0; axis < 3; ++axis)
        panels[static_cast<size_t>(axis)].series.push_back({t.name, t.colour, Axis(rebased, axis), false});
    }
    out << "\n";

    std::ofstream frame_csv(options.out_dir + "/" + sequence.name + ".csv");
    frame_csv << "run_frame,video_frame,truth_yaw,truth_pitch,truth_roll";
    for (const TrackerTotals& t : totals) frame_csv << ',' << t.name << "_yaw," << t.name << "_pitch," << t.name << "_roll," << t.name << "_valid," << t.name << "_reinit";
    frame_csv << "\n";
    for (size_t i = 0; i < order.size(); ++i) {
      frame_csv << i << ',' << order[i];
      for (const Panel& panel : panels) frame_csv << ',' << panel.series[0].values[i];
      for (size_t k = 0; k < totals.size(); ++k) {
        for (const Panel& panel : panels) frame_csv << ',' << panel.series[k + 1].values[i];
        frame_csv << ',' << runs[k].valid[i] << ',' << runs[k].reinitialised[i];
      }
      frame_csv << "\n";
    }
    WriteImage(options.out_dir + "/" + sequence.name + "_pose.png",
               PlotPanels(sequence.name + ": re-based pose against ground truth", panels));
    std::vector<const TrackerRun*> run_pointers;
    for (const TrackerRun& run : runs) run_pointers.push_back(&run);
    const cv::Mat sheet = SnapshotSheet(run_pointers);
    if (!sheet.empty()) WriteImage(options.out_dir + "/" + sequence.name + "_frames.png", sheet);
  }

  out << std::left << std::setw(kNameWidth) << "overall" << std::right;
  for (const TrackerTotals& t : totals)
    out << Cells(t.errors.Total(), static_cast<double>(t.valid) / static_cast<double>(t.frames), t.reinitialisations);
  out << "\n\n";
  for (const TrackerTotals& t : totals) {
    const AxisErrors e = t.errors.Total();
    out << std::fixed << std::setprecision(2) << t.name << ": RMS yaw " << e.rms[0] << ", pitch " << e.rms[1]
        << ", roll " << e.rms[2] << "; " << std::setprecision(1) << static_cast<double>(t.frames) / t.seconds
        << " frames/s over " << t.frames << " frames\n";
    summary << "overall," << t.name << ',' << t.frames << ',' << e.mae[0] << ',' << e.mae[1] << ',' << e.mae[2] << ','
            << e.rms[0] << ',' << e.rms[1] << ',' << e.rms[2] << ','
            << static_cast<double>(t.valid) / static_cast<double>(t.frames) << ',' << t.reinitialisations << ','
            << static_cast<double>(t.frames) / t.seconds << '\n';
  }
  const auto landmarks = std::find_if(totals.begin(), totals.end(), [](const TrackerTotals& t) { return t.name == "landmarks"; });
  for (const TrackerTotals& t : totals) {
    if (landmarks == totals.end() || &t == &*landmarks) continue;
    const auto ratio = [](double a, double b) { return b > 0 ? a / b : 0.0; };
    out << std::setprecision(2) << t.name << " / landmarks: mean error "
        << ratio(t.errors.Total().MeanMae(), landmarks->errors.Total().MeanMae()) << "x, speed "
        << ratio(static_cast<double>(t.frames) / t.seconds, static_cast<double>(landmarks->frames) / landmarks->seconds)
        << "x\n";
  }
  out << "\nthe first pose, against the truth at its frame (not re-based: every later frame inherits its error)\n";
  for (const TrackerTotals& t : totals) out << t.name << ": " << t.first_pose.Summary() << "\n";
  out << "\nerror by the tracker's confidence (re-based, frames with a pose of its own)\n";
  for (const TrackerTotals& t : totals) {
    out << t.name << ":\n";
    t.by_confidence.Print(out);
  }
  if (options.loop_iterations > 1) {
    out << "\nstability (thesis 8.7.2): mean error per forward-and-back iteration\n";
    for (const TrackerTotals& t : totals) {
      out << t.name << ":";
      for (size_t it = 0; it < t.per_iteration.size(); ++it)
        if (it < 3 || it + 3 >= t.per_iteration.size() || it % 5 == 4)
          out << " [" << it + 1 << "] " << std::setprecision(2) << t.per_iteration[it].Total().MeanMae();
      out << "\n";
    }
  }
  summary.close();
  if (!summary) throw std::runtime_error("cannot write '" + options.out_dir + "/summary.csv'");
  return 0;
}

}  // namespace gazed::flattrack_eval
