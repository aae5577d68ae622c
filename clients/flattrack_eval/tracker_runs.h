#pragma once

#include <functional>
#include <set>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "headpose/baseline/landmark_baseline.h"
#include "headpose/flat_track.h"
#include "headpose/fused/fused_head_pose.h"
#include "headpose/head_pose.h"

namespace gazed::flattrack_eval {

/// One tracker over one run of frames.
struct TrackerRun {
  std::vector<headpose::EulerDeg> poses;      ///< per frame of the run; the last pose held while lost
  std::vector<bool> valid;          ///< the tracker had a pose of its own at that frame
  std::vector<bool> reinitialised;  ///< it re-initialised (flat-track) or re-detected (landmarks)
  std::vector<double> confidence;   ///< the tracker's own, [0, 1]
  double seconds = 0;               ///< spent in Track(), wall clock, one thread
  std::vector<cv::Mat> snapshots;   ///< frames at the requested indices with the tracker drawn
  double ValidFraction() const;
  int Reinitialisations() const;
};

/// All frames of a video, RGB (the trackers' order; OpenCV decodes BGR). @throws std::runtime_error naming the file if it cannot be
/// opened or holds no frame.
std::vector<cv::Mat> ReadVideo(const std::string& path);

/// Runs flat-track over frames[order[0]], frames[order[1]], ...; draws DrawFlatTrack on
/// the frames whose run index is in `snapshot_at`; `progress(frames done)` after each.
TrackerRun RunFlatTrack(const std::vector<cv::Mat>& frames, const std::vector<int>& order,
                        const headpose::FlatTrackOptions& params, const std::set<int>& snapshot_at = {},
                        const std::function<void(int)>& progress = {});

/// The same for the landmark baseline.
TrackerRun RunLandmarks(const std::vector<cv::Mat>& frames, const std::vector<int>& order,
                        const headpose::LandmarkBaselineOptions& params, const std::set<int>& snapshot_at = {},
                        const std::function<void(int)>& progress = {});

/// The same for the two in one filter.
TrackerRun RunFused(const std::vector<cv::Mat>& frames, const std::vector<int>& order,
                    const headpose::FusedHeadPoseOptions& params, const std::set<int>& snapshot_at = {},
                    const std::function<void(int)>& progress = {});

}  // namespace gazed::flattrack_eval
