#include "service/stages/head_pose_stage.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "service/dds/dds_messages.h"
#include "service/dds/topics.h"

namespace gazed {
namespace {

headpose::FlatTrackParams ParamsFor(double focal_px) {
  headpose::FlatTrackParams params;
  params.focal_px = focal_px;
  return params;
}

}  // namespace

HeadPoseStage::HeadPoseStage(DdsParticipant& dds, std::string camera, double focal_px)
    : camera_(std::move(camera)),
      frame_id_(OpticalFrameId(camera_)),
      tracker_(ParamsFor(focal_px)),
      writer_(dds, HeadPoseTopic(camera_), FrameWriterQos()) {}

void HeadPoseStage::OnFrame(const Frame& frame) {
  cv::Mat bgr;
  cv::cvtColor(frame.rgb, bgr, cv::COLOR_RGB2BGR);
  HeadPoseSample sample{0, frame.stamp_ns, frame.sequence, tracker_.Track(bgr)};
  gaze_msgs::msg::HeadPose message = ToHeadPoseMessage(sample.estimate, frame.stamp_ns, frame_id_);
  writer_.Write(message);
  {
    const std::lock_guard lock(mutex_);
    sample.count = latest_ ? latest_->count + 1 : 1;
    latest_ = sample;
  }
  updated_.notify_all();
}

std::optional<HeadPoseSample> HeadPoseStage::Latest() const {
  const std::lock_guard lock(mutex_);
  return latest_;
}

std::optional<HeadPoseSample> HeadPoseStage::WaitNewer(uint64_t after,
                                                       std::chrono::steady_clock::time_point deadline) const {
  std::unique_lock lock(mutex_);
  updated_.wait_until(lock, deadline, [&] { return latest_ && latest_->count > after; });
  if (latest_ && latest_->count > after) return latest_;
  return std::nullopt;
}

}  // namespace gazed
