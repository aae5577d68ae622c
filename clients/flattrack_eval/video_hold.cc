#include "clients/flattrack_eval/video_hold.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <limits>
#include <iomanip>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>
#include <opencv2/videoio.hpp>

#include "clients/flattrack_eval/pose_plot.h"
#include "clients/tools/progress_bar.h"
#include "common/option_checks.h"
#include "headpose/baseline/landmark_baseline.h"
#include "headpose/draw_flat_track.h"

namespace gazed::flattrack_eval {
namespace {

double Seconds(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// One axis of re-based poses, NaN where the tracker had no pose of its own.
std::vector<double> Axis(const std::vector<headpose::EulerDeg>& poses, const std::vector<bool>& valid,
                         double headpose::EulerDeg::*axis) {
  std::vector<double> out(valid.size(), std::numeric_limits<double>::quiet_NaN());
  for (size_t i = 0; i < poses.size(); ++i) {
    if (valid[i]) out[i] = poses[i].*axis;
  }
  return out;
}

void WriteCsv(const std::string& path, const PoseAgreement& agreement, const std::vector<bool>& flat_valid,
              const std::vector<bool>& landmark_valid, const std::vector<double>& confidence,
              const std::vector<double>& on_face_marks) {
  std::ofstream csv(path);
  csv << "frame,flat_track_valid,flat_track_yaw,flat_track_pitch,flat_track_roll,landmarks_valid,landmarks_yaw,"
         "landmarks_pitch,landmarks_roll,flat_track_confidence,on_face_check\n";
  for (size_t i = 0; i < flat_valid.size(); ++i) {
    csv << i;
    for (const auto& [valid, poses] : {std::pair{&flat_valid, &agreement.a}, std::pair{&landmark_valid, &agreement.b}}) {
      csv << ',' << (*valid)[i];
      for (double headpose::EulerDeg::*axis : {&headpose::EulerDeg::yaw, &headpose::EulerDeg::pitch, &headpose::EulerDeg::roll}) {
        csv << ',';
        if ((*valid)[i] && i < poses->size()) csv << (*poses)[i].*axis;
      }
    }
    csv << ',' << confidence[i] << ',';
    if (!std::isnan(on_face_marks[i])) csv << (on_face_marks[i] > 0.5 ? "on" : "off");
    csv << '\n';
  }
  if (!csv) throw std::runtime_error("cannot write '" + path + "'");
}

}  // namespace

bool VideoHoldOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.Require(!video_path.empty(), "video_path", "''", "a file");
  check.Require(!out_dir.empty(), "out_dir", "''", "a directory");
  check.AtLeast("max_frames", max_frames, 0);
  check.InRange("width", width, 16, 4096);
  check.Positive("check_every", check_every);
  return check.Done(error);
}

VideoHoldReport RunVideoHold(const VideoHoldOptions& options, headpose::FlatTrackOptions params, std::ostream& out) {
  if (std::string error; !options.IsValid(&error)) throw std::invalid_argument("video hold options: " + error);
  cv::VideoCapture video(options.video_path, cv::CAP_FFMPEG);
  if (!video.isOpened()) throw std::runtime_error("cannot open video '" + options.video_path + "'");
  const int total = static_cast<int>(video.get(cv::CAP_PROP_FRAME_COUNT));
  const int frames = options.max_frames > 0 && (total <= 0 || options.max_frames < total) ? options.max_frames : total;
  cv::CascadeClassifier faces(headpose::kFrontalFaceCascade);
  if (faces.empty()) throw std::runtime_error(std::string("cannot load ") + headpose::kFrontalFaceCascade + " (opencv-data)");

  VideoHoldReport report;
  report.video_fps = video.get(cv::CAP_PROP_FPS);
  headpose::FlatTrack tracker(params);
  headpose::LandmarkBaselineOptions landmark_options;
  landmark_options.focal_px = params.focal_px;
  headpose::LandmarkBaseline landmarks(landmark_options);
  std::vector<headpose::EulerDeg> flat_poses, landmark_poses;
  std::vector<bool> flat_valid, landmark_valid;
  std::vector<double> confidence, on_face_marks;
  std::vector<cv::Mat> snapshots;
  tools::ProgressBar bar("flat-track and landmarks on " + options.video_path, frames);
  int run = 0;
  bool was_tracked = false;
  for (cv::Mat raw, small, frame; (frames <= 0 || report.frames < frames) && video.read(raw);) {
    cv::resize(raw, small, cv::Size(options.width, raw.rows * options.width / raw.cols), 0, 0, cv::INTER_AREA);
    cv::cvtColor(small, frame, cv::COLOR_BGR2RGB);
    auto start = std::chrono::steady_clock::now();
    const headpose::HeadPoseEstimate e = tracker.Track(frame);
    report.seconds += Seconds(start);
    start = std::chrono::steady_clock::now();
    const headpose::LandmarkPose landmark = landmarks.Track(frame);
    report.landmark_seconds += Seconds(start);
    report.landmark_found += landmark.found;
    flat_poses.push_back(e.euler);
    flat_valid.push_back(e.tracked && e.oriented);
    landmark_poses.push_back(landmark.euler);
    landmark_valid.push_back(landmark.found);
    report.tracked += e.tracked;
    report.oriented += e.tracked && e.oriented;
    report.reinitialisations += e.reinitialised;
    report.losses += was_tracked && !e.tracked;
    was_tracked = e.tracked;
    run = e.tracked ? run + 1 : 0;
    report.longest_tracked_run = std::max(report.longest_tracked_run, run);
    confidence.push_back(e.tracked ? e.confidence : 0);
    double mark = std::numeric_limits<double>::quiet_NaN();
    if (report.frames % options.check_every == 0) {
      cv::Mat grey;
      cv::cvtColor(frame, grey, cv::COLOR_RGB2GRAY);
      std::vector<cv::Rect> found;
      faces.detectMultiScale(grey, found, 1.1, 5, 0, cv::Size(40, 40));
      if (!found.empty()) {
        const cv::Rect box = *std::max_element(found.begin(), found.end(), [](auto& a, auto& b) { return a.area() < b.area(); });
        const cv::Rect near(box.x - box.width / 4, box.y - box.height / 4, box.width * 3 / 2, box.height * 3 / 2);
        const bool on = e.tracked && near.contains(tracker.state().outline.center);
        ++report.checked;
        report.on_face += on;
        mark = on ? 1.05 : -0.05;
      }
    }
    on_face_marks.push_back(mark);
    if (frames > 0 && report.frames % std::max(1, frames / 6) == frames / 12) {
      cv::Mat shown = frame.clone();
      headpose::DrawFlatTrack(shown, tracker.state());
      snapshots.push_back(shown);
    }
    ++report.frames;
    bar.Update(report.frames);
  }
  bar.Finish();
  if (report.frames == 0) throw std::runtime_error("video '" + options.video_path + "' has no frame OpenCV can decode");
  report.agreement = ComparePoses(flat_poses, flat_valid, landmark_poses, landmark_valid);
  const PoseAgreement& agreement = report.agreement;

  const double fps = report.video_fps > 0 ? report.video_fps : 25;
  auto pct = [&](int n, int of) { return of > 0 ? 100.0 * n / of : 0.0; };
  out << std::fixed << std::setprecision(1) << options.video_path << ": " << report.frames << " frames ("
      << report.frames / fps << " s)\n"
      << "  flat-track: tracked " << pct(report.tracked, report.frames) << "% of frames, with a pose "
      << pct(report.oriented, report.frames) << "%; longest run tracked without a loss " << report.longest_tracked_run << " frames ("
      << report.longest_tracked_run / fps << " s)\n"
      << "  lost " << report.losses << " times, re-initialised " << report.reinitialisations << " times ("
      << report.reinitialisations / (report.frames / fps / 60) << " per minute)\n"
      << "  on the face (where the head is, not its angles; Viola-Jones check every " << options.check_every
      << " frames): " << report.on_face << " of " << report.checked << " checks (" << pct(report.on_face, report.checked)
      << "%)\n"
      << "  landmark baseline: a pose on " << pct(report.landmark_found, report.frames) << "% of frames\n";
  if (agreement.both > 0) {
    out << "  agreement with the landmark baseline (both re-based to the first frame both have a pose), over the "
        << agreement.both << " frames both do (" << pct(agreement.both, report.frames) << "%):\n"
        << std::setprecision(2) << "    mean |difference| yaw " << agreement.mean_abs[0] << ", pitch " << agreement.mean_abs[1]
        << ", roll " << agreement.mean_abs[2] << ", mean " << agreement.MeanAbs() << " deg; within the thesis' floor (yaw, roll "
        << std::setprecision(0) << kThesisFloorDeg.yaw << ", pitch " << kThesisFloorDeg.pitch << " deg) on "
        << std::setprecision(1) << pct(agreement.within, agreement.both) << "% of them\n";
  } else {
    out << "  agreement with the landmark baseline: no frame where both have a pose\n";
  }
  const double flat_fps = report.frames / report.seconds, landmark_fps = report.frames / report.landmark_seconds;
  out << "  frames/s in Track(): flat-track " << flat_fps << ", landmarks " << landmark_fps << " (flat-track "
      << std::setprecision(2) << flat_fps / landmark_fps << "x)\n";

  const Panel timeline{.axis_label = "confidence; face checks",
                       .series = {{"confidence", cv::Scalar(200, 80, 0), confidence, false},
                                  {"face check: on (1.05), off (-0.05)", cv::Scalar(0, 150, 0), on_face_marks, true}},
                       .lo = -0.1,
                       .hi = 1.1,
                       .fit = false};
  std::vector<Panel> panels;
  for (const auto& [name, axis] : {std::pair{"yaw (deg)", &headpose::EulerDeg::yaw}, std::pair{"pitch (deg)", &headpose::EulerDeg::pitch},
                                   std::pair{"roll (deg)", &headpose::EulerDeg::roll}}) {
    panels.push_back({.axis_label = name,
                      .series = {{"flat-track", cv::Scalar(200, 80, 0), Axis(agreement.a, flat_valid, axis), false},
                                 {"landmark baseline", cv::Scalar(0, 0, 200), Axis(agreement.b, landmark_valid, axis), false}}});
  }
  panels.push_back(timeline);
  const cv::Mat plot = PlotPanels("flat-track and the landmark baseline on " + options.video_path, panels, 1200);
  if (!cv::imwrite(options.out_dir + "/video_timeline.png", plot))
    throw std::runtime_error("cannot write '" + options.out_dir + "/video_timeline.png'");
  WriteCsv(options.out_dir + "/video_poses.csv", agreement, flat_valid, landmark_valid, confidence, on_face_marks);
  if (!snapshots.empty()) {
    cv::Mat sheet;
    cv::hconcat(snapshots, sheet);
    cv::cvtColor(sheet, sheet, cv::COLOR_RGB2BGR);  // imwrite takes OpenCV's order
    if (!cv::imwrite(options.out_dir + "/video_frames.png", sheet))
      throw std::runtime_error("cannot write '" + options.out_dir + "/video_frames.png'");
  }
  return report;
}

}  // namespace gazed::flattrack_eval
