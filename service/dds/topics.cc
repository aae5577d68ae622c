#include "service/dds/topics.h"

namespace gazed {
namespace dds = eprosima::fastdds::dds;

namespace {

constexpr int kFrameDepth = 4;

// Writer and reader QoS share these policies, and must agree on them to match.
template <typename Qos>
Qos Reliable(Qos qos, dds::DurabilityQosPolicyKind durability, int depth) {
  qos.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  qos.durability().kind = durability;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = depth;
  return qos;
}

}  // namespace

std::string ImageTopic(const std::string& camera_name) {
  return "rt/gazed/" + camera_name + "/image_raw";
}

std::string PoseTopic(const std::string& camera_name) { return "rt/gazed/" + camera_name + "/pose"; }

std::string RobotImageTopic(const std::string& eye_name) { return "rt/robot/" + eye_name + "/image_raw"; }

std::string RobotPoseTopic(const std::string& eye_name) { return "rt/robot/" + eye_name + "/pose"; }

dds::DataWriterQos CommandWriterQos() {
  auto qos = Reliable(dds::DATAWRITER_QOS_DEFAULT, dds::VOLATILE_DURABILITY_QOS, 1);
  qos.history().kind = dds::KEEP_ALL_HISTORY_QOS;
  return qos;
}

dds::DataReaderQos CommandReaderQos() {
  auto qos = Reliable(dds::DATAREADER_QOS_DEFAULT, dds::VOLATILE_DURABILITY_QOS, 1);
  qos.history().kind = dds::KEEP_ALL_HISTORY_QOS;
  return qos;
}

std::string HeadPoseTopic(const std::string& camera_name) { return "rt/gazed/" + camera_name + "/head_pose"; }

std::string OpticalFrameId(const std::string& camera_name) {
  return camera_name + "_optical_frame";
}

dds::DataWriterQos FrameWriterQos() {
  auto qos = Reliable(dds::DATAWRITER_QOS_DEFAULT, dds::VOLATILE_DURABILITY_QOS, kFrameDepth);
  // Frames are larger than a UDP datagram: fragments go out from Fast DDS's own thread.
  qos.publish_mode().kind = dds::ASYNCHRONOUS_PUBLISH_MODE;
  qos.endpoint().history_memory_policy =
      eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  return qos;
}

dds::DataReaderQos FrameReaderQos() {
  auto qos = Reliable(dds::DATAREADER_QOS_DEFAULT, dds::VOLATILE_DURABILITY_QOS, kFrameDepth);
  qos.endpoint().history_memory_policy =
      eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  return qos;
}

dds::DataWriterQos StatusWriterQos() {
  return Reliable(dds::DATAWRITER_QOS_DEFAULT, dds::TRANSIENT_LOCAL_DURABILITY_QOS, 1);
}

dds::DataReaderQos StatusReaderQos() {
  return Reliable(dds::DATAREADER_QOS_DEFAULT, dds::TRANSIENT_LOCAL_DURABILITY_QOS, 1);
}

}  // namespace gazed
