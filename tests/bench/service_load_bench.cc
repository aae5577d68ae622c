// gazed under load: 100 gRPC clients at once (70 polling status at 20 Hz, 10 finding by
// name back to back, 20 on the event stream) and 10 DDS frame subscribers while the robot pokes, against
// a running gazed on the simulated robot. Reports calls/s and latency of status and find,
// events received, each subscriber's frame rate, and gazed's own camera rate before the
// load (the baseline) and under it.
//
//   service_load_bench [--address HOST:PORT] [--domain N] [--seconds S]
#include <atomic>
#include <chrono>
#include <cstdio>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <grpcpp/grpcpp.h>

#include "clients/latency_stats.h"
#include "gaze/v1/gaze.grpc.pb.h"
#include "sensor_msgs/msg/ImagePubSubTypes.h"
#include "service/dds/dds_endpoint.h"
#include "service/dds/dds_participant.h"
#include "service/dds/topics.h"

namespace {

using Clock = std::chrono::steady_clock;
using gaze::v1::Gaze;

constexpr int kStatusClients = 70, kFindClients = 10, kEventClients = 20, kDdsSubscribers = 10;
constexpr auto kStatusEvery = std::chrono::milliseconds(50);  // a status client polls at 20 Hz, as a dashboard does

double Ms(Clock::time_point since) { return std::chrono::duration<double, std::milli>(Clock::now() - since).count(); }

grpc::ClientContext* Deadline(grpc::ClientContext* context, int seconds) {
  context->set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(seconds));
  return context;
}

double CameraRate(Gaze::Stub& stub) {
  grpc::ClientContext context;
  gaze::v1::Status status;
  return stub.GetStatus(Deadline(&context, 10), {}, &status).ok() ? status.frame_rate_hz() : -1;
}

// Pokes what lies along a direction and waits for the end; the stage it ended in.
gaze::v1::PokeStage Poke(Gaze::Stub& stub, double azimuth_deg, double elevation_deg, std::string* id) {
  gaze::v1::PokeRequest request;
  request.mutable_direction()->set_azimuth_deg(azimuth_deg);
  request.mutable_direction()->set_elevation_deg(elevation_deg);
  gaze::v1::PokeOperation op;
  grpc::ClientContext context;
  if (!stub.Poke(Deadline(&context, 30), request, &op).ok()) return gaze::v1::FAILED;
  *id = op.id();
  gaze::v1::WatchPokeRequest watch;
  watch.set_id(op.id());
  grpc::ClientContext watch_context;
  auto reader = stub.WatchPoke(Deadline(&watch_context, 240), watch);
  while (reader->Read(&op)) {
  }
  reader->Finish();
  return op.stage();
}

}  // namespace

int main(int argc, char** argv) {
  std::string address = "127.0.0.1:50051";
  int domain = 0, seconds = 60;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--address") address = argv[i + 1];
    if (flag == "--domain") domain = std::stoi(argv[i + 1]);
    if (flag == "--seconds") seconds = std::stoi(argv[i + 1]);
  }
  auto main_stub = Gaze::NewStub(grpc::CreateChannel(address, grpc::InsecureChannelCredentials()));
  const double baseline_hz = CameraRate(*main_stub);
  if (baseline_hz < 0) {
    std::fprintf(stderr, "service_load_bench: no gazed at %s (start it on the simulated robot)\n", address.c_str());
    return 1;
  }
  // The car of the default scene, poked and named, for the finds.
  std::string poke_id;
  const gaze::v1::PokeStage first = Poke(*main_stub, -7, -57, &poke_id);
  std::printf("setup: %s %s\n", poke_id.c_str(), gaze::v1::PokeStage_Name(first).c_str());
  gaze::v1::ListObjectsResponse objects;
  grpc::ClientContext list_context;
  main_stub->ListObjects(Deadline(&list_context, 10), {}, &objects);
  for (int i = 0; i < 3 && objects.objects_size() > 0; ++i) {
    gaze::v1::NameRequest name;
    name.set_word("load car");
    name.set_object(objects.objects(0).id());
    gaze::v1::Word word;
    grpc::ClientContext context;
    main_stub->Name(Deadline(&context, 10), name, &word);
  }

  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::vector<double> status_ms, find_ms;
  std::map<std::string, int> find_outcomes, poke_outcomes;
  std::atomic<long> events{0};
  std::vector<std::thread> threads;
  for (int c = 0; c < kStatusClients + kFindClients + kEventClients; ++c) {
    threads.emplace_back([&, c] {
      auto stub = Gaze::NewStub(grpc::CreateChannel(address, grpc::InsecureChannelCredentials()));  // a client each
      if (c < kStatusClients) {
        for (auto next = Clock::now(); !stop; next += kStatusEvery) {
          std::this_thread::sleep_until(next);
          const auto start = Clock::now();
          grpc::ClientContext context;
          gaze::v1::Status status;
          const bool ok = stub->GetStatus(Deadline(&context, 10), {}, &status).ok();
          const std::lock_guard lock(mutex);
          if (ok) status_ms.push_back(Ms(start));
        }
      } else if (c < kStatusClients + kFindClients) {
        while (!stop) {
          const auto start = Clock::now();
          gaze::v1::FindRequest request;
          request.set_word("load car");
          gaze::v1::FindResult found;
          grpc::ClientContext context;
          const grpc::Status status = stub->Find(Deadline(&context, 60), request, &found);
          const std::lock_guard lock(mutex);
          ++find_outcomes[status.ok() ? "OK" : std::to_string(status.error_code())];
          if (status.ok()) find_ms.push_back(Ms(start));
        }
      } else {
        grpc::ClientContext context;
        gaze::v1::SubscribeRequest request;
        auto reader = stub->Subscribe(Deadline(&context, seconds + 30), request);
        for (gaze::v1::Event e; !stop && reader->Read(&e);) ++events;
        context.TryCancel();
      }
    });
  }
  threads.emplace_back([&] {  // the robot pokes throughout, one poke every 10 s
    for (auto next = Clock::now(); !stop; next += std::chrono::seconds(10)) {
      std::this_thread::sleep_until(next);
      std::string id;
      const gaze::v1::PokeStage stage = Poke(*main_stub, -7, -57, &id);
      const std::lock_guard lock(mutex);
      ++poke_outcomes[gaze::v1::PokeStage_Name(stage)];
    }
  });
  std::vector<long> frames(kDdsSubscribers, 0);
  for (int s = 0; s < kDdsSubscribers; ++s) {
    threads.emplace_back([&, s] {
      gazed::DdsOptions options;
      options.domain = domain;
      options.name = "load_subscriber_" + std::to_string(s);
      gazed::DdsParticipant dds(options);
      gazed::TypedReader<sensor_msgs::msg::ImagePubSubType> reader(dds, gazed::ImageTopic("left_eye"), gazed::FrameReaderQos());
      sensor_msgs::msg::Image image;
      while (!stop) frames[static_cast<size_t>(s)] += reader.Take(0.2, &image) ? 1 : 0;
    });
  }
  const auto start = Clock::now();
  std::this_thread::sleep_for(std::chrono::seconds(seconds));
  const double loaded_hz = CameraRate(*main_stub);
  stop = true;
  const double elapsed_s = Ms(start) / 1000;
  for (std::thread& t : threads) t.join();

  std::printf("%d s against %s: %d status clients, %d find clients, %d event streams, %d DDS subscribers, poking\n", seconds,
              address.c_str(), kStatusClients, kFindClients, kEventClients, kDdsSubscribers);
  std::printf("  GetStatus  %.0f calls/s, %s\n", status_ms.size() / elapsed_s, gazectl::ToString(gazectl::Summarise(status_ms)).c_str());
  std::printf("  Find       %.2f calls/s, %s; outcomes:", find_ms.size() / elapsed_s, gazectl::ToString(gazectl::Summarise(find_ms)).c_str());
  for (const auto& [code, n] : find_outcomes) std::printf(" %s x%d", code.c_str(), n);
  std::printf("\n  pokes:");
  for (const auto& [stage, n] : poke_outcomes) std::printf(" %s x%d", stage.c_str(), n);
  std::printf("\n  events received on %d streams: %ld (%.0f a stream a second)\n", kEventClients, events.load(),
              events.load() / elapsed_s / kEventClients);
  std::printf("  DDS frames a subscriber a second:");
  for (const long f : frames) std::printf(" %.1f", f / elapsed_s);
  std::printf("\n  gazed's camera rate: %.1f Hz before the load (baseline), %.1f Hz under it (ratio %.2f)\n", baseline_hz, loaded_hz,
              loaded_hz / baseline_hz);
  return 0;
}
