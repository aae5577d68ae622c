#include "service/stages/head_pose_stage.h"

#include <cmath>

#include "service/dds/dds_messages.h"
#include "service/dds/topics.h"

namespace gazed {

HeadPoseStage::HeadPoseStage(DdsParticipant& dds, std::string camera, const std::string& tracker, double focal_px)
    : camera_(std::move(camera)),
      frame_id_(OpticalFrameId(camera_)),
      focal_px_(focal_px),
      tracker_(headpose::MakeHeadPoseTracker(tracker, focal_px)),
      writer_(dds, HeadPoseTopic(camera_), FrameWriterQos()),
      worker_([this](Frame& frame) { Track(frame); }) {}

void HeadPoseStage::Track(const Frame& frame) {
  headpose::CameraMotion camera = headpose::StillCamera();
  if (frame.X_WorldCamera && last_R_WorldCamera_) {
    const Eigen::Matrix3d R_now_before = frame.X_WorldCamera->linear().transpose() * *last_R_WorldCamera_;
    const cv::Point2d principal((frame.rgb.cols - 1) / 2.0, (frame.rgb.rows - 1) / 2.0);
    camera = headpose::MotionOfTurn(R_now_before, focal_px_, principal);
  }
  last_R_WorldCamera_ = frame.X_WorldCamera ? std::optional<Eigen::Matrix3d>(frame.X_WorldCamera->linear()) : std::nullopt;
  HeadPoseSample sample{0, frame.stamp_ns, frame.sequence, tracker_(frame.rgb, camera)};
  gaze_msgs::msg::HeadPose message = ToHeadPoseMessage(sample.estimate, frame.stamp_ns, frame_id_);
  writer_.Write(message);
  latest_.Put(sample);
}

namespace {

std::optional<HeadPoseSample> Numbered(const std::optional<Mailbox<HeadPoseSample>::Mail>& mail) {
  if (!mail) return std::nullopt;
  HeadPoseSample sample = mail->value;
  sample.count = mail->number;
  return sample;
}

}  // namespace

std::optional<HeadPoseSample> HeadPoseStage::Latest() const { return Numbered(latest_.Latest()); }

std::optional<HeadPoseSample> HeadPoseStage::WaitNewer(uint64_t after,
                                                       std::chrono::steady_clock::time_point deadline) const {
  return Numbered(latest_.WaitNewer(after, deadline));
}

}  // namespace gazed
