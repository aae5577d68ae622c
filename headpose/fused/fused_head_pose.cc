#include "headpose/fused/fused_head_pose.h"

#include <algorithm>
#include <stdexcept>

#include <Eigen/Geometry>

#include "common/option_checks.h"

namespace gazed::headpose {

bool FusedHeadPoseOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.Nested("flat_track", flat_track);
  check.Nested("landmarks", landmarks);
  check.InRange("min_landmark_confidence", min_landmark_confidence, 0.0, 1.0);
  check.Require(landmark_gain > 0 && landmark_gain <= 1, "landmark_gain", landmark_gain, "in (0, 1]");
  check.AtLeast("hold_frames", hold_frames, 0);
  return check.Done(error);
}

namespace {

const FusedHeadPoseOptions& Checked(const FusedHeadPoseOptions& options) {
  if (std::string error; !options.IsValid(&error)) throw std::invalid_argument("fused head pose options: " + error);
  return options;
}

}  // namespace

FusedHeadPose::FusedHeadPose(const FusedHeadPoseOptions& options)
    : options_(Checked(options)), flat_track_(options.flat_track), landmarks_(options.landmarks) {}

void FusedHeadPose::Reset() {
  flat_track_.Reset();
  landmarks_.Reset();
  pose_.reset();
  last_flat_.reset();
  last_confidence_ = 0;
  unsupported_ = 0;
}

FusedPose FusedHeadPose::Track(const cv::Mat& rgb, const CameraMotion& camera) {
  const HeadPoseEstimate flat = flat_track_.Track(rgb, camera);
  landmark_ = landmarks_.Track(rgb, camera);
  FusedPose out;

  std::optional<Eigen::Matrix3d> flat_now;
  if (flat.tracked && flat.oriented) flat_now = RotationFromEuler(flat.euler);
  // A re-initialisation jumps flat-track's own estimate: that is no motion of the head.
  if (pose_ && flat_now && last_flat_ && !flat.reinitialised) {
    pose_ = Eigen::Matrix3d(*flat_now * last_flat_->transpose() * *pose_);
    out.carried = true;
  }
  last_flat_ = flat_now;

  const bool confident = landmark_.found && landmark_.confidence >= options_.min_landmark_confidence;
  if (confident) {
    const Eigen::Matrix3d measured = RotationFromEuler(landmark_.euler);
    if (!pose_) {
      pose_ = measured;
      out.anchored = true;
    } else {
      const Eigen::Quaterniond now(*pose_), target(measured);
      pose_ = now.slerp(options_.landmark_gain, target).normalized().toRotationMatrix();
    }
    out.corrected = true;
  } else if (!pose_ && flat_now) {
    pose_ = flat_now;
    out.anchored = true;
    out.carried = true;
  }

  if (!pose_) return out;
  if (out.carried || out.corrected) {
    unsupported_ = 0;
    last_confidence_ = std::max(out.carried ? flat.confidence : 0.0, out.corrected ? landmark_.confidence : 0.0);
  } else if (++unsupported_ > options_.hold_frames) {
    pose_.reset();
    return out;
  }
  out.found = true;
  out.euler = EulerFromRotation(*pose_);
  out.confidence = last_confidence_ * (1.0 - static_cast<double>(unsupported_) / (options_.hold_frames + 1));
  return out;
}

}  // namespace gazed::headpose
