// Camera frames between two processes over gazed's DDS setup: latency (stamp to receipt)
// and drops for each frame size at a fixed rate. A 64x48 stream measured in the same run
// is the baseline the larger sizes are compared with.
//
//   dds_frame_bench [--seconds S] [--rate HZ] [--domain N]
// The child role (--publish WxH --frames N ...) is started by the bench itself.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <string>
#include <thread>

#include "clients/latency_stats.h"
#include "sensor_msgs/msg/ImagePubSubTypes.h"
#include "service/base/pacer.h"
#include "service/base/wall_clock.h"
#include "service/camera/test_scene.h"
#include "service/dds/dds_endpoint.h"
#include "service/dds/dds_messages.h"
#include "service/dds/publishers.h"
#include "service/dds/topics.h"

namespace {

struct Options {
  double seconds = 10, rate_hz = 30;
  int domain = 150;
  int width = 0, height = 0;  // set in the publisher role
  long frames = 0;
};

gazed::DdsParticipant Join(int domain, const char* name) {
  gazed::DdsOptions options;
  options.domain = domain;
  options.name = name;
  return gazed::DdsParticipant(options);
}

int Publish(const Options& options) {
  gazed::DdsParticipant dds = Join(options.domain, "bench_publisher");
  gazed::FramePublisher publisher(dds, gazed::ImageTopic("bench"), gazed::OpticalFrameId("bench"));
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (publisher.matched_readers() == 0 && std::chrono::steady_clock::now() < give_up) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  if (publisher.matched_readers() == 0) return 1;
  const gazed::TestScene scene(cv::Size(options.width, options.height));
  gazed::Pacer pacer(options.rate_hz);
  std::stop_source never;
  for (long i = 0; i < options.frames; ++i) {
    pacer.WaitNextTick(never.get_token());
    gazed::Frame frame{scene.Render(static_cast<double>(i) / options.rate_hz), 0,
                       static_cast<uint64_t>(i), std::nullopt};
    frame.stamp_ns = gazed::WallClockNs();  // after rendering: measure transport only
    publisher.Publish(frame);
  }
  std::this_thread::sleep_for(std::chrono::seconds(2));  // let reliable repairs finish
  return 0;
}

struct Result {
  long received = 0, gaps = 0;
  gazectl::LatencySummary latency;
};

Result Subscribe(const Options& options, const char* self, int width, int height) {
  gazed::DdsParticipant dds = Join(options.domain, "bench_subscriber");
  gazed::TypedReader<sensor_msgs::msg::ImagePubSubType> reader(dds, gazed::ImageTopic("bench"),
                                                               gazed::FrameReaderQos());
  const long frames = static_cast<long>(options.seconds * options.rate_hz);
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const pid_t child = fork();
  if (child == 0) {
    const std::string rate = std::to_string(options.rate_hz), domain = std::to_string(options.domain),
                      count = std::to_string(frames);
    execl(self, self, "--publish", size.c_str(), "--frames", count.c_str(), "--rate", rate.c_str(),
          "--domain", domain.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  Result result;
  std::vector<double> latency_ms;
  sensor_msgs::msg::Image image;
  int64_t last = -1;
  while (result.received < frames) {
    int64_t sequence = 0;
    if (!reader.Take(result.received == 0 ? 30.0 : 3.0, &image, &sequence)) break;
    latency_ms.push_back(static_cast<double>(gazed::WallClockNs() -
                                             gazed::FromStamp(image.header().stamp())) * 1e-6);
    if (last >= 0) result.gaps += static_cast<long>(sequence - last - 1);
    last = sequence;
    ++result.received;
  }
  int status = 0;
  waitpid(child, &status, 0);
  result.latency = gazectl::Summarise(latency_ms);
  std::printf("  %-8s sent %ld, received %ld, dropped %ld (sequence gaps %ld), latency %s\n",
              size.c_str(), frames, result.received, frames - result.received, result.gaps,
              gazectl::ToString(result.latency).c_str());
  std::fflush(stdout);
  return result;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i], value = argv[i + 1];
    if (flag == "--seconds") options.seconds = std::stod(value);
    else if (flag == "--rate") options.rate_hz = std::stod(value);
    else if (flag == "--domain") options.domain = std::stoi(value);
    else if (flag == "--frames") options.frames = std::stol(value);
    else if (flag == "--publish") std::sscanf(value.c_str(), "%dx%d", &options.width, &options.height);
  }
  if (options.width > 0) return Publish(options);

  std::printf("DDS frames between two processes, %.0f Hz for %.0f s per size (domain %d)\n",
              options.rate_hz, options.seconds, options.domain);
  const Result baseline = Subscribe(options, argv[0], 64, 48);
  bool lost = baseline.received < static_cast<long>(options.seconds * options.rate_hz);
  for (const auto& [w, h] : {std::pair{320, 240}, std::pair{640, 480}}) {
    const Result result = Subscribe(options, argv[0], w, h);
    lost |= result.received < static_cast<long>(options.seconds * options.rate_hz);
    std::printf("           median latency %.2fx the 64x48 baseline\n",
                result.latency.median_ms / baseline.latency.median_ms);
  }
  return lost ? 1 : 0;
}
