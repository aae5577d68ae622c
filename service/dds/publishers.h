#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <thread>

#include "gaze_msgs/msg/StatusPubSubTypes.h"
#include "geometry_msgs/msg/PoseStampedPubSubTypes.h"
#include "sensor_msgs/msg/ImagePubSubTypes.h"
#include "service/base/frame.h"
#include "service/base/status_board.h"
#include "service/dds/dds_endpoint.h"

namespace gazed {

/// Publishes camera frames as sensor_msgs/Image on `topic` (rt/gazed/<camera>/image_raw
/// for gazed), stamped in optical frame `frame_id`, and, when a frame knows its camera
/// pose and `pose_topic` is not empty, that pose as geometry_msgs/PoseStamped with the
/// same stamp. Publish() is called from one thread.
class FramePublisher {
 public:
  /// @throws std::runtime_error if a DDS writer cannot be created.
  FramePublisher(DdsParticipant& dds, const std::string& topic, const std::string& frame_id,
                 const std::string& pose_topic = "");

  void Publish(const Frame& frame);

  /// Readers of the frame topic currently matched.
  int matched_readers() const { return writer_.matched_readers(); }

  /// Frames Fast DDS refused, since start.
  uint64_t failed_writes() const { return failed_writes_; }

 private:
  TypedWriter<sensor_msgs::msg::ImagePubSubType> writer_;
  std::unique_ptr<TypedWriter<geometry_msgs::msg::PoseStampedPubSubType>> pose_writer_;
  std::string frame_id_;
  sensor_msgs::msg::Image message_;  // reused: no per-frame allocation of the pixel buffer
  std::atomic<uint64_t> failed_writes_{0};
};

/// Publishes the heartbeat (gaze_msgs/Status on rt/gazed/status) from `board` at a fixed
/// rate on its own thread, from construction until destruction.
class HeartbeatPublisher {
 public:
  /// @pre rate_hz > 0. @throws std::runtime_error if the DDS writer cannot be created.
  HeartbeatPublisher(DdsParticipant& dds, const StatusBoard& board, double rate_hz);
  ~HeartbeatPublisher();

 private:
  TypedWriter<gaze_msgs::msg::StatusPubSubType> writer_;
  std::jthread thread_;
};

}  // namespace gazed
