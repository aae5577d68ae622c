#include "clients/flattrack_eval/tracker_runs.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>

#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

#include "headpose/baseline/draw_landmarks.h"
#include "headpose/draw_flat_track.h"

namespace gazed::flattrack_eval {
namespace {

/// Times `track(frame)` per frame and collects its pose, holding the last valid one.
template <typename Track, typename Draw>
TrackerRun Run(const std::vector<cv::Mat>& frames, const std::vector<int>& order, const std::set<int>& snapshot_at,
               const std::function<void(int)>& progress, Track track, Draw draw) {
  TrackerRun run;
  headpose::EulerDeg last;
  for (size_t i = 0; i < order.size(); ++i) {
    const cv::Mat& frame = frames.at(static_cast<size_t>(order[i]));
    const auto start = std::chrono::steady_clock::now();
    const auto [valid, reinitialised, pose, confidence] = track(frame);
    run.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (valid) last = pose;
    run.poses.push_back(last);
    run.valid.push_back(valid);
    run.reinitialised.push_back(reinitialised);
    run.confidence.push_back(confidence);
    if (snapshot_at.count(static_cast<int>(i))) {
      cv::Mat shown = frame.clone();
      draw(shown);
      run.snapshots.push_back(shown);
    }
    if (progress) progress(static_cast<int>(i) + 1);
  }
  return run;
}

struct Step {
  bool valid, reinitialised;
  headpose::EulerDeg pose;
  double confidence;
};

}  // namespace

double TrackerRun::ValidFraction() const {
  return valid.empty() ? 0 : static_cast<double>(std::count(valid.begin(), valid.end(), true)) / static_cast<double>(valid.size());
}

int TrackerRun::Reinitialisations() const {
  return static_cast<int>(std::count(reinitialised.begin(), reinitialised.end(), true));
}

std::vector<cv::Mat> ReadVideo(const std::string& path) {
  cv::VideoCapture video(path, cv::CAP_FFMPEG);
  if (!video.isOpened()) throw std::runtime_error("cannot open video '" + path + "'");
  std::vector<cv::Mat> frames;
  for (cv::Mat frame; video.read(frame);) {
    cv::Mat rgb;
    cv::cvtColor(frame, rgb, cv::COLOR_BGR2RGB);
    frames.push_back(rgb);
  }
  if (frames.empty()) throw std::runtime_error("video '" + path + "' has no frame OpenCV can decode");
  return frames;
}

TrackerRun RunFlatTrack(const std::vector<cv::Mat>& frames, const std::vector<int>& order,
                        const headpose::FlatTrackOptions& params, const std::set<int>& snapshot_at,
                        const std::function<void(int)>& progress) {
  headpose::FlatTrack tracker(params);
  return Run(
      frames, order, snapshot_at, progress,
      [&](const cv::Mat& frame) {
        const headpose::HeadPoseEstimate e = tracker.Track(frame);
        return Step{e.tracked && e.oriented, e.reinitialised, e.euler, e.confidence};
      },
      [&](cv::Mat& shown) { headpose::DrawFlatTrack(shown, tracker.state()); });
}

TrackerRun RunLandmarks(const std::vector<cv::Mat>& frames, const std::vector<int>& order,
                        const headpose::LandmarkBaselineOptions& params, const std::set<int>& snapshot_at,
                        const std::function<void(int)>& progress) {
  headpose::LandmarkBaseline tracker(params);
  headpose::LandmarkPose pose;
  return Run(
      frames, order, snapshot_at, progress,
      [&](const cv::Mat& frame) {
        pose = tracker.Track(frame);
        return Step{pose.found, pose.detected, pose.euler, pose.confidence};
      },
      [&](cv::Mat& shown) { headpose::DrawLandmarks(shown, pose); });
}

TrackerRun RunFused(const std::vector<cv::Mat>& frames, const std::vector<int>& order,
                    const headpose::FusedHeadPoseOptions& params, const std::set<int>& snapshot_at,
                    const std::function<void(int)>& progress) {
  headpose::FusedHeadPose tracker(params);
  return Run(
      frames, order, snapshot_at, progress,
      [&](const cv::Mat& frame) {
        const headpose::FusedPose pose = tracker.Track(frame);
        return Step{pose.found, pose.anchored, pose.euler, pose.confidence};
      },
      [&](cv::Mat& shown) {
        headpose::DrawFlatTrack(shown, tracker.flat_track().state());
        headpose::DrawLandmarks(shown, tracker.landmarks());
      });
}

}  // namespace gazed::flattrack_eval
