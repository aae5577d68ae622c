#include "service/dds/publishers.h"

#include "service/base/log.h"
#include "service/base/pacer.h"
#include "service/dds/dds_messages.h"
#include "service/dds/topics.h"

namespace gazed {

FramePublisher::FramePublisher(DdsParticipant& dds, const std::string& topic, const std::string& frame_id,
                               const std::string& pose_topic)
    : writer_(dds, topic, FrameWriterQos()), frame_id_(frame_id) {
  if (!pose_topic.empty()) {
    pose_writer_ = std::make_unique<TypedWriter<geometry_msgs::msg::PoseStampedPubSubType>>(dds, pose_topic,
                                                                                             FrameWriterQos());
  }
}

void FramePublisher::Publish(const Frame& frame) {
  if (pose_writer_ != nullptr && frame.X_WorldCamera) {
    geometry_msgs::msg::PoseStamped pose = ToPoseMessage(*frame.X_WorldCamera, frame.stamp_ns, "world");
    pose_writer_->Write(pose);
  }
  ToImageMessage(frame, frame_id_, &message_);
  if (!writer_.Write(message_) && failed_writes_++ == 0) {
    GAZED_LOG(Warn) << "DDS refused frame " << frame.sequence << " (later failures are counted)";
  }
}

HeartbeatPublisher::HeartbeatPublisher(DdsParticipant& dds, const StatusBoard& board,
                                       double rate_hz)
    : writer_(dds, kStatusTopic, StatusWriterQos()) {
  thread_ = std::jthread([this, &board, rate_hz](std::stop_token stop) {
    Pacer pacer(rate_hz);
    while (const auto now_ns = pacer.WaitNextTick(stop)) {
      gaze_msgs::msg::Status status = ToStatusMessage(board.Snapshot(), *now_ns);
      writer_.Write(status);
    }
  });
}

HeartbeatPublisher::~HeartbeatPublisher() {
  thread_.request_stop();
  thread_.join();
}

}  // namespace gazed
