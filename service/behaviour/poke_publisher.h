#pragma once

#include <mutex>

#include "gaze_msgs/msg/SegmentationPubSubTypes.h"
#include "sensor_msgs/msg/ImagePubSubTypes.h"
#include "service/behaviour/poke_record.h"
#include "service/dds/dds_endpoint.h"

namespace gazed {

/// Publishes each finished poke on DDS: the record as gaze_msgs/Segmentation on
/// rt/gazed/segmentation and, for one that cut its object out, the mask as a mono8
/// sensor_msgs/Image on rt/gazed/segmentation/mask with the same stamp. Thread-safe.
class PokePublisher {
 public:
  /// `frame_id`: the left eye's optical frame. @throws std::runtime_error if a writer
  /// cannot be made.
  PokePublisher(DdsParticipant& dds, std::string frame_id);
  /// False if DDS refused either message.
  bool Publish(const PokeRecord& record);

 private:
  std::mutex mutex_;
  std::string frame_id_;
  TypedWriter<gaze_msgs::msg::SegmentationPubSubType> record_writer_;
  TypedWriter<sensor_msgs::msg::ImagePubSubType> mask_writer_;
};

/// The record as a DDS message, stamped `stamp_ns` in `frame_id`.
gaze_msgs::msg::Segmentation ToSegmentationMessage(const PokeRecord& record, int64_t stamp_ns,
                                                   const std::string& frame_id);

}  // namespace gazed
