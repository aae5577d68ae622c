#include "service/stages/head_pose_stage.h"

#include <cmath>

#include <opencv2/core/eigen.hpp>

#include "service/dds/dds_messages.h"
#include "service/dds/topics.h"

namespace gazed {

HeadPoseStage::HeadPoseStage(DdsParticipant& dds, std::string camera, const std::string& tracker,
                             const tracking::Pinhole& camera_model)
    : camera_(std::move(camera)),
      frame_id_(OpticalFrameId(camera_)),
      camera_model_(camera_model),
      tracker_(headpose::MakeHeadPoseTracker(tracker, camera_model.fx)),
      writer_(dds, HeadPoseTopic(camera_), FrameWriterQos()),
      worker_([this](Frame& frame) { Track(frame); }) {}

void HeadPoseStage::Track(const Frame& frame) {
  headpose::CameraMotion camera = headpose::StillCamera();
  if (frame.X_WorldCamera && last_X_WorldCamera_) {
    cv::eigen2cv(tracking::EgoMotion(camera_model_, *last_X_WorldCamera_, *frame.X_WorldCamera), camera);
  }
  last_X_WorldCamera_ = frame.X_WorldCamera;
  const headpose::TrackedHead head = tracker_(frame.rgb, camera);
  HeadPoseSample sample{0, frame.stamp_ns, frame.sequence, head.estimate};
  gaze_msgs::msg::HeadPose message = ToHeadPoseMessage(head.estimate, head.points, frame.stamp_ns, frame_id_);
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
