// `gazectl watch frames`: a second DDS participant reading a camera topic.
#include <cmath>
#include <csignal>
#include <cstdio>
#include <string>
#include <vector>

#include "clients/latency_stats.h"
#include "clients/verbs.h"
#include "sensor_msgs/msg/ImagePubSubTypes.h"
#include "service/base/wall_clock.h"
#include "service/dds/dds_endpoint.h"
#include "service/dds/dds_messages.h"
#include "service/dds/topics.h"

namespace gazectl {
namespace {

volatile std::sig_atomic_t g_interrupted = 0;

void OnInterrupt(int) { g_interrupted = 1; }

/// Counts frames, drops (gaps in the writer's sequence numbers) and latency per interval.
struct FrameTally {
  long frames = 0;
  long dropped = 0;
  std::vector<double> latency_ms;  ///< empty for sim-time stamps (said once, at the first frame)

  void Print(const char* label, double seconds) const {
    const std::string latency = latency_ms.empty() ? "" : ", latency " + ToString(Summarise(latency_ms));
    std::printf("%s %ld frames, %.1f Hz, dropped %ld%s\n", label, frames,
                seconds > 0 ? static_cast<double>(frames) / seconds : 0.0, dropped, latency.c_str());
    std::fflush(stdout);
  }
};

}  // namespace

int RunWatchFrames(const Args& args) {
  const WatchFramesArgs watch = ParseWatchFramesArgs(args.rest);
  const std::string topic = gazed::ImageTopic(watch.camera);
  gazed::DdsOptions options;
  options.domain = args.domain;
  options.interface = args.dds_interface;
  options.peers = args.dds_peers;
  options.name = "gazectl";
  gazed::DdsParticipant dds(options);
  gazed::TypedReader<sensor_msgs::msg::ImagePubSubType> reader(dds, topic,
                                                               gazed::FrameReaderQos());
  std::signal(SIGINT, OnInterrupt);
  std::printf("watching %s on DDS domain %d\n", topic.c_str(), args.domain);
  std::fflush(stdout);

  FrameTally total, interval;
  int64_t last_sequence = -1;
  const int64_t start_ns = gazed::WallClockNs(), timeout_ns = static_cast<int64_t>(args.timeout_s * 1e9);
  int64_t interval_start_ns = start_ns, last_frame_ns = start_ns;
  sensor_msgs::msg::Image image;
  while (!g_interrupted && (watch.count == 0 || total.frames < watch.count)) {
    int64_t sequence = 0;
    const bool took = reader.Take(0.2, &image, &sequence);
    const int64_t now_ns = gazed::WallClockNs();
    if (!took && now_ns - last_frame_ns > timeout_ns) {
      std::fprintf(stderr,
                   "gazectl: no frame on %s in DDS domain %d for %g s: is gazed running on "
                   "this domain? (--domain sets it)\n",
                   topic.c_str(), args.domain, args.timeout_s);
      return 1;
    }
    if (watch.count > 0 && now_ns - start_ns > timeout_ns) break;  // --timeout bounds the whole watch
    if (!took) continue;
    last_frame_ns = now_ns;
    const double latency_ms = static_cast<double>(last_frame_ns - gazed::FromStamp(image.header().stamp())) * 1e-6;
    const bool wall_clock_stamp = std::abs(latency_ms) < 3.6e6;  // within an hour of now
    const long dropped = last_sequence < 0 ? 0 : static_cast<long>(sequence - last_sequence - 1);
    last_sequence = sequence;
    if (total.frames == 0) {
      std::printf("first frame: %ux%u %s, frame %s\n", image.width(), image.height(),
                  image.encoding().c_str(), image.header().frame_id().c_str());
      if (!wall_clock_stamp) std::printf("no latency: the frames are stamped with sim time, not the wall clock\n");
    }
    for (FrameTally* tally : {&total, &interval}) {
      ++tally->frames;
      tally->dropped += dropped;
      if (wall_clock_stamp) tally->latency_ms.push_back(latency_ms);
    }
    if (last_frame_ns - interval_start_ns >= 1'000'000'000) {
      interval.Print("  last second:", static_cast<double>(last_frame_ns - interval_start_ns) * 1e-9);
      interval = FrameTally();
      interval_start_ns = last_frame_ns;
    }
  }
  total.Print("total:", static_cast<double>(last_frame_ns - start_ns) * 1e-9);
  if (watch.count > 0 && total.frames < watch.count && !g_interrupted) {
    std::fprintf(stderr, "gazectl: only %ld of %ld frames on %s within %g s (--timeout S bounds the whole stream)\n",
                 total.frames, watch.count, topic.c_str(), args.timeout_s);
    return 1;
  }
  return 0;
}

}  // namespace gazectl
