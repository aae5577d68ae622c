#include "service/behaviour/poke_publisher.h"

#include <cmath>

#include "service/dds/dds_messages.h"
#include "service/dds/topics.h"

namespace gazed {

gaze_msgs::msg::Segmentation ToSegmentationMessage(const PokeRecord& r, int64_t stamp_ns, const std::string& frame_id) {
  gaze_msgs::msg::Segmentation m;
  m.header().stamp(ToStamp(stamp_ns));
  m.header().frame_id(frame_id);
  m.id(r.id());
  m.stage(PokeStageName(r.stage));
  m.message(r.message);
  m.action(PokeActionName(r.action));
  m.who(r.who);
  m.arm(r.arm);
  m.target_x(r.target_Torso.x());
  m.target_y(r.target_Torso.y());
  m.target_z(r.target_Torso.z());
  m.box_x(r.features.box.x);
  m.box_y(r.features.box.y);
  m.box_width(r.features.box.width);
  m.box_height(r.features.box.height);
  m.area_px(r.features.area_px);
  m.hu_moments().assign(r.features.hu.begin(), r.features.hu.end());
  m.colour_histogram().assign(r.features.histogram.begin(), r.features.histogram.end());
  m.segment_ms(r.segment_ms);
  m.cycle_s(r.cycle_s);
  return m;
}

PokePublisher::PokePublisher(DdsParticipant& dds, std::string frame_id)
    : frame_id_(std::move(frame_id)),
      record_writer_(dds, kSegmentationTopic, StatusWriterQos()),
      mask_writer_(dds, kSegmentationMaskTopic, StatusWriterQos()) {}

bool PokePublisher::Publish(const PokeRecord& record) {
  const double stamp_s = record.contact_s > 0 ? record.contact_s : record.started_s;
  const auto stamp_ns = static_cast<int64_t>(std::llround(stamp_s * 1e9));
  const std::lock_guard lock(mutex_);
  gaze_msgs::msg::Segmentation message = ToSegmentationMessage(record, stamp_ns, frame_id_);
  bool ok = record_writer_.Write(message);
  if (record.stage == PokeStage::kDone && !record.mask.empty()) {
    sensor_msgs::msg::Image mask;
    ToImageMessage(record.mask, stamp_ns, frame_id_, &mask);
    ok = mask_writer_.Write(mask) && ok;
  }
  return ok;
}

}  // namespace gazed
