#pragma once

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "clients/gazeview/contact_frames.h"
#include "clients/gazeview/live_clients.h"
#include "service/dds/dds_participant.h"

namespace gazeview {

/// gazed's DDS topics, forwarded to the pages: both eyes and the attention map as JPEG
/// frames, the gaze, flat-track's head pose, recognition's sightings and each poke's
/// segmentation (its mask as PNG, with the left-eye frame nearest its contact stamp).
/// One reader thread per topic; frames are encoded only while a page is connected.
class DdsFeeds {
 public:
  /// Joins `options.domain` and starts reading. @throws std::runtime_error if DDS refuses.
  DdsFeeds(const gazed::DdsOptions& options, LiveClients* live);
  DdsFeeds(const DdsFeeds&) = delete;
  DdsFeeds& operator=(const DdsFeeds&) = delete;
  /// Stops the readers (within 0.2 s) and leaves the domain.
  ~DdsFeeds();

 private:
  template <typename PubSubType, typename Handler>
  void Follow(const std::string& topic, bool frames, Handler handler);
  void FollowAll();
  void FollowCamera(const std::string& camera);

  LiveClients* live_;
  std::unique_ptr<gazed::DdsParticipant> dds_;
  ContactFrames contact_frames_;
  std::atomic<bool> stopping_{false};
  std::vector<std::thread> readers_;
};

/// A frame as the page reads it: a 4-byte big-endian length, that many bytes of JSON
/// header ({"channel", "width", "height", "stamp_ns", "received_ns", "sequence"}), then the
/// encoded image (JPEG or PNG).
std::string FramePacket(const std::string& header_json, const std::string& image);

}  // namespace gazeview
