#include "service/stages/head_pose_stage.h"

#include <cmath>

#include "service/dds/dds_messages.h"
#include "service/dds/topics.h"

namespace gazed {

HeadPoseStage::HeadPoseStage(DdsParticipant& dds, std::string camera, const std::string& tracker, double focal_px)
    : camera_(std::move(camera)),
      frame_id_(OpticalFrameId(camera_)),
      tracker_(headpose::MakeHeadPoseTracker(tracker, focal_px)),
      writer_(dds, HeadPoseTopic(camera_), FrameWriterQos()),
      worker_([this](Frame& frame) { Track(frame); }) {}

void HeadPoseStage::Track(const Frame& frame) {
  HeadPoseSample sample{0, frame.stamp_ns, frame.sequence, tracker_(frame.rgb)};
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
