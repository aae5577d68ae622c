#include "clients/gazeview/dds_feeds.h"

#include <utility>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "gaze_msgs/msg/GazeStatePubSubTypes.h"
#include "gaze_msgs/msg/HeadPosePubSubTypes.h"
#include "gaze_msgs/msg/RecognitionPubSubTypes.h"
#include "gaze_msgs/msg/SegmentationPubSubTypes.h"
#include "sensor_msgs/msg/ImagePubSubTypes.h"
#include "service/base/wall_clock.h"
#include "service/dds/dds_endpoint.h"
#include "service/dds/dds_messages.h"
#include "service/dds/topics.h"

namespace gazeview {
namespace {

using nlohmann::json;

constexpr int kJpegQuality = 80;
constexpr int64_t kContactSpanNs = 20'000'000'000;  // a poke's record comes a few seconds after its contact

// The image as JPEG (colour) or PNG (a mono8 mask, which must stay exact); "" if it is not
// rgb8/mono8. A colour image wider than `width` (> 0) is shrunk to it first: a page draws
// it no wider, and a quarter of the pixels is a quarter of the encoding and the decoding.
std::string Encode(const sensor_msgs::msg::Image& image, int width = 0) {
  const bool mono = image.encoding() == "mono8";
  if (!mono && image.encoding() != "rgb8") return "";
  const cv::Mat wrapped(static_cast<int>(image.height()), static_cast<int>(image.width()), mono ? CV_8UC1 : CV_8UC3,
                        const_cast<unsigned char*>(image.data().data()), image.step());
  cv::Mat bgr = wrapped;
  if (!mono && width > 0 && width < wrapped.cols) {
    cv::resize(wrapped, bgr, cv::Size(width, std::max(1, wrapped.rows * width / wrapped.cols)), 0, 0, cv::INTER_AREA);
  }
  if (!mono) cv::cvtColor(bgr, bgr, cv::COLOR_RGB2BGR);
  std::vector<unsigned char> bytes;
  if (mono) {
    cv::imencode(".png", bgr, bytes);
  } else {
    cv::imencode(".jpg", bgr, bytes, {cv::IMWRITE_JPEG_QUALITY, kJpegQuality});
  }
  return std::string(bytes.begin(), bytes.end());
}

json Header(const std::string& channel, const sensor_msgs::msg::Image& image, int64_t stamp_ns, int64_t sequence) {
  return {{"channel", channel},   {"width", image.width()},  {"height", image.height()},
          {"stamp_ns", stamp_ns}, {"received_ns", gazed::WallClockNs()}, {"sequence", sequence}};
}

json ToJson(const gaze_msgs::msg::GazeState& gaze) {
  return {{"type", "gaze"},
          {"stamp_ns", gazed::FromStamp(gaze.header().stamp())},
          {"mode", gaze.mode()},
          {"eyes_done", gaze.eyes_done()},
          {"neck_done", gaze.neck_done()},
          {"azimuth_deg", gaze.gaze_azimuth_deg()},
          {"elevation_deg", gaze.gaze_elevation_deg()},
          {"fixation", {gaze.fixation_x(), gaze.fixation_y(), gaze.fixation_z()}},
          {"target", gaze.target()},
          {"tracker_state", gaze.tracker_state()},
          {"target_u", gaze.target_u()},
          {"target_v", gaze.target_v()}};
}

json ToJson(const gaze_msgs::msg::HeadPose& pose) {
  const auto& flat = pose.flat_track();
  json points = json::array();
  for (const auto& p : pose.points()) points.push_back({p.u(), p.v(), p.side()});
  return {{"type", "head_pose"},
          {"stamp_ns", gazed::FromStamp(pose.header().stamp())},
          {"tracked", pose.tracked()},
          {"oriented", pose.oriented()},
          {"held", pose.held()},
          {"x", flat.x()},
          {"y", flat.y()},
          {"scale", flat.z()},
          {"theta", flat.theta()},
          {"yaw_deg", pose.yaw_deg()},
          {"pitch_deg", pose.pitch_deg()},
          {"roll_deg", pose.roll_deg()},
          {"confidence", pose.confidence()},
          {"points", points}};
}

json ToJson(const gaze_msgs::msg::Recognition& recognition) {
  json sightings = json::array();
  for (const auto& s : recognition.sightings()) {
    sightings.push_back({{"object", s.object()},
                         {"box", {s.box_x(), s.box_y(), s.box_width(), s.box_height()}},
                         {"centre", {s.centre_u(), s.centre_v()}},
                         {"confidence", s.confidence()}});
  }
  return {{"type", "recognition"},
          {"stamp_ns", gazed::FromStamp(recognition.header().stamp())},
          {"known_objects", recognition.known_objects()},
          {"sightings", sightings}};
}

json ToJson(const gaze_msgs::msg::Segmentation& s) {
  return {{"type", "segmentation"},
          {"stamp_ns", gazed::FromStamp(s.header().stamp())},
          {"id", s.id()},
          {"stage", s.stage()},
          {"message", s.message()},
          {"action", s.action()},
          {"who", s.who()},
          {"arm", s.arm()},
          {"box", {s.box_x(), s.box_y(), s.box_width(), s.box_height()}},
          {"area_px", s.area_px()},
          {"segment_ms", s.segment_ms()},
          {"cycle_s", s.cycle_s()}};
}

}  // namespace

std::string FramePacket(const std::string& header_json, const std::string& image) {
  const auto n = static_cast<uint32_t>(header_json.size());
  std::string packet = {static_cast<char>(n >> 24), static_cast<char>(n >> 16), static_cast<char>(n >> 8),
                        static_cast<char>(n)};
  return packet + header_json + image;
}

DdsFeeds::DdsFeeds(const gazed::DdsOptions& options, LiveClients* live)
    : live_(live), dds_(std::make_unique<gazed::DdsParticipant>(options)), contact_frames_(kContactSpanNs) {
  try {
    FollowAll();
  } catch (...) {
    stopping_ = true;
    for (std::thread& reader : readers_) reader.join();
    throw;
  }
}

void DdsFeeds::FollowAll() {
  FollowCamera("left_eye");
  FollowCamera("right_eye");
  FollowCamera(gazed::kAttentionCamera);
  Follow<gaze_msgs::msg::GazeStatePubSubType>(gazed::kGazeStateTopic, true, [this](const auto& m, int64_t) {
    live_->PublishText("gaze", ToJson(m).dump(), 1);
  });
  Follow<gaze_msgs::msg::HeadPosePubSubType>(gazed::HeadPoseTopic("left_eye"), true, [this](const auto& m, int64_t) {
    live_->PublishText("head_pose", ToJson(m).dump(), 1);
  });
  Follow<gaze_msgs::msg::RecognitionPubSubType>(gazed::kRecognitionTopic, false, [this](const auto& m, int64_t) {
    live_->PublishText("recognition", ToJson(m).dump(), 1);
  });
  Follow<gaze_msgs::msg::SegmentationPubSubType>(gazed::kSegmentationTopic, false, [this](const auto& m, int64_t) {
    live_->PublishText("segmentation", ToJson(m).dump(), 1);
  });
  Follow<sensor_msgs::msg::ImagePubSubType>(gazed::kSegmentationMaskTopic, false, [this](const auto& m, int64_t seq) {
    const int64_t stamp_ns = gazed::FromStamp(m.header().stamp());
    live_->PublishFrame("mask", FramePacket(Header("mask", m, stamp_ns, seq).dump(), Encode(m)));
    auto [contact_stamp_ns, contact] = contact_frames_.Nearest(stamp_ns);
    if (contact.empty()) return;  // the contact was before this viewer started
    live_->PublishFrame("contact", FramePacket(Header("contact", m, contact_stamp_ns, seq).dump(), contact));
  });
}

DdsFeeds::~DdsFeeds() {
  stopping_ = true;
  for (std::thread& reader : readers_) reader.join();
}

void DdsFeeds::FollowCamera(const std::string& camera) {
  const bool left = camera == "left_eye";
  Follow<sensor_msgs::msg::ImagePubSubType>(gazed::ImageTopic(camera), true, [this, camera, left](const auto& m,
                                                                                                 int64_t seq) {
    if (!live_->Wanted(camera) && !(left && live_->Wanted("contact"))) return;  // the left eye's frames are the contact frames
    const int64_t stamp_ns = gazed::FromStamp(m.header().stamp());
    std::string image = Encode(m, live_->FrameWidth());  // the header keeps the camera's size: overlays are in its pixels
    if (image.empty()) return;
    if (left) contact_frames_.Add(stamp_ns, image);
    live_->PublishFrame(camera, FramePacket(Header(camera, m, stamp_ns, seq).dump(), image));
  });
}

template <typename PubSubType, typename Handler>
void DdsFeeds::Follow(const std::string& topic, bool frames, Handler handler) {
  auto reader = std::make_shared<gazed::TypedReader<PubSubType>>(
      *dds_, topic, frames ? gazed::FrameReaderQos() : gazed::StatusReaderQos());
  readers_.emplace_back([this, reader, handler] {
    typename PubSubType::type message;
    int64_t sequence = 0;
    while (!stopping_) {
      if (reader->Take(0.2, &message, &sequence)) handler(message, sequence);
    }
  });
}

}  // namespace gazeview
