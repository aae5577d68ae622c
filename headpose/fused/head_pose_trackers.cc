#include "headpose/fused/head_pose_trackers.h"

#include <memory>
#include <stdexcept>

#include "headpose/baseline/landmark_baseline.h"
#include "headpose/fused/fused_head_pose.h"

namespace gazed::headpose {
namespace {

constexpr double kHeadHalfWidthM = 0.075;  // an average head's

std::vector<TrackedPoint> MeshPoints(const FlatTrack& tracker) {
  std::vector<TrackedPoint> points;
  for (const MeshNode& node : tracker.state().mesh) {
    points.push_back({node.p.x, node.p.y, node.has_surface ? (node.s.x < 0 ? -1 : 1) : 0});
  }
  return points;
}

}  // namespace

const std::vector<std::string>& HeadPoseTrackerNames() {
  static const std::vector<std::string> names{"flat-track", "landmarks", "fused"};
  return names;
}

HeadPoseTracker MakeHeadPoseTracker(const std::string& name, double focal_px) {
  FlatTrackOptions flat_options;
  flat_options.focal_px = focal_px;
  LandmarkBaselineOptions landmark_options;
  landmark_options.focal_px = focal_px;
  if (name == "flat-track") {
    auto tracker = std::make_shared<FlatTrack>(flat_options);
    return [tracker](const cv::Mat& rgb, const CameraMotion& camera) {
      const HeadPoseEstimate estimate = tracker->Track(rgb, camera);
      return TrackedHead{estimate, MeshPoints(*tracker)};
    };
  }
  if (name == "landmarks") {
    auto tracker = std::make_shared<LandmarkBaseline>(landmark_options);
    return [tracker](const cv::Mat& rgb, const CameraMotion& camera) {
      const LandmarkPose pose = tracker->Track(rgb, camera);
      HeadPoseEstimate out;
      out.tracked = out.oriented = pose.found;
      out.reinitialised = pose.detected && pose.found;
      out.euler = pose.euler;
      out.position = pose.translation_m / kHeadHalfWidthM;
      out.confidence = pose.confidence;
      TrackedHead head{out, {}};
      if (pose.found) {
        for (const cv::Point2f& p : pose.landmarks) head.points.push_back({p.x, p.y, 0});
      }
      return head;
    };
  }
  if (name == "fused") {
    FusedHeadPoseOptions options;
    options.flat_track = flat_options;
    options.landmarks = landmark_options;
    auto tracker = std::make_shared<FusedHeadPose>(options);
    return [tracker](const cv::Mat& rgb, const CameraMotion& camera) {
      const FusedPose pose = tracker->Track(rgb, camera);
      HeadPoseEstimate out = tracker->flat_track().state().estimate;  // the outline, coordinates, position
      out.tracked = out.tracked || pose.found;
      out.oriented = pose.carried || pose.corrected;
      out.held = pose.found && !out.oriented;
      out.reinitialised = pose.anchored;
      out.euler = pose.euler;
      out.confidence = pose.confidence;
      return TrackedHead{out, MeshPoints(tracker->flat_track())};
    };
  }
  std::string names;
  for (const std::string& n : HeadPoseTrackerNames()) names += (names.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown head pose tracker '" + name + "' (" + names + ")");
}

}  // namespace gazed::headpose
