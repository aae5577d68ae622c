#include "clients/flattrack_eval/video_hold.h"

#include <algorithm>
#include <chrono>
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
#include "headpose/draw_flat_track.h"

namespace gazed::flattrack_eval {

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
  std::vector<double> confidence, on_face_marks;
  std::vector<cv::Mat> snapshots;
  tools::ProgressBar bar("flat-track on " + options.video_path, frames);
  int run = 0;
  bool was_tracked = false;
  for (cv::Mat raw, small, frame; (frames <= 0 || report.frames < frames) && video.read(raw);) {
    cv::resize(raw, small, cv::Size(options.width, raw.rows * options.width / raw.cols), 0, 0, cv::INTER_AREA);
    cv::cvtColor(small, frame, cv::COLOR_BGR2RGB);
    const auto start = std::chrono::steady_clock::now();
    const headpose::HeadPoseEstimate e = tracker.Track(frame);
    report.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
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

  const double fps = report.video_fps > 0 ? report.video_fps : 25;
  auto pct = [&](int n, int of) { return of > 0 ? 100.0 * n / of : 0.0; };
  out << std::fixed << std::setprecision(1) << options.video_path << ": " << report.frames << " frames ("
      << report.frames / fps << " s)\n"
      << "  tracked " << pct(report.tracked, report.frames) << "% of frames, with a pose " << pct(report.oriented, report.frames)
      << "%; longest hold " << report.longest_tracked_run << " frames (" << report.longest_tracked_run / fps << " s)\n"
      << "  lost " << report.losses << " times, re-initialised " << report.reinitialisations << " times ("
      << report.reinitialisations / (report.frames / fps / 60) << " per minute)\n"
      << "  on the face (Viola-Jones check every " << options.check_every << " frames): " << report.on_face << " of "
      << report.checked << " checks (" << pct(report.on_face, report.checked) << "%)\n"
      << "  " << report.frames / report.seconds << " frames/s in Track()\n";

  const Panel timeline{.axis_label = "confidence; face checks",
                       .series = {{"confidence", cv::Scalar(200, 80, 0), confidence, false},
                                  {"face check: on (1.05), off (-0.05)", cv::Scalar(0, 150, 0), on_face_marks, true}},
                       .lo = -0.1,
                       .hi = 1.1,
                       .fit = false};
  const cv::Mat plot = PlotPanels("flat-track on " + options.video_path, {timeline}, 1200);
  if (!cv::imwrite(options.out_dir + "/video_timeline.png", plot))
    throw std::runtime_error("cannot write '" + options.out_dir + "/video_timeline.png'");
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
