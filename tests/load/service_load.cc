#include "tests/load/service_load.h"

#include <atomic>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <mutex>
#include <thread>

#include <grpcpp/grpcpp.h>

#include "clients/grpc_call.h"
#include "clients/latency_stats.h"
#include "gaze/v1/gaze.grpc.pb.h"
#include "gaze_msgs/msg/GazeStatePubSubTypes.h"
#include "sensor_msgs/msg/ImagePubSubTypes.h"
#include "service/dds/dds_endpoint.h"
#include "service/dds/dds_participant.h"
#include "service/dds/topics.h"

namespace gazed::testing {
namespace {

using Clock = std::chrono::steady_clock;
using gaze::v1::Gaze;

constexpr auto kStatusEvery = std::chrono::milliseconds(50);  // a status client polls at 20 Hz
constexpr auto kPokeEvery = std::chrono::seconds(10);
constexpr double kCarAzimuthDeg = -7, kCarElevationDeg = -57;  // the default scene's car, from the eyes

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

// Pokes the car and waits for the end; the stage it ended in, and why if not done.
std::string Poke(Gaze::Stub& stub, std::string* id) {
  gaze::v1::PokeRequest request;
  request.mutable_direction()->set_azimuth_deg(kCarAzimuthDeg);
  request.mutable_direction()->set_elevation_deg(kCarElevationDeg);
  gaze::v1::PokeOperation op;
  grpc::ClientContext context;
  if (const grpc::Status status = stub.Poke(Deadline(&context, 30), request, &op); !status.ok()) {
    return std::string("refused, ") + gazectl::CodeName(status.error_code()) + ": " + status.error_message();
  }
  *id = op.id();
  gaze::v1::WatchPokeRequest watch;
  watch.set_id(op.id());
  grpc::ClientContext watch_context;
  auto reader = stub.WatchPoke(Deadline(&watch_context, 240), watch);
  while (reader->Read(&op)) {
  }
  reader->Finish();
  return gaze::v1::PokeStage_Name(op.stage()) + (op.stage() == gaze::v1::DONE ? "" : ": " + op.message());
}

// Pokes the car and names what it filed "load car", three times, for the finds.
std::string Setup(Gaze::Stub& stub) {
  std::string id;
  const std::string outcome = Poke(stub, &id);
  gaze::v1::ListObjectsResponse objects;
  grpc::ClientContext list_context;
  stub.ListObjects(Deadline(&list_context, 10), {}, &objects);
  for (int i = 0; i < 3 && objects.objects_size() > 0; ++i) {
    gaze::v1::NameRequest name;
    name.set_word("load car");
    name.set_object(objects.objects(0).id());
    gaze::v1::Word word;
    grpc::ClientContext context;
    stub.Name(Deadline(&context, 10), name, &word);
  }
  return id + " " + outcome;
}

}  // namespace

ServiceLoadFigures ServiceLoad(const ServiceLoadOptions& o) {
  ServiceLoadFigures f;
  auto main_stub = Gaze::NewStub(grpc::CreateChannel(o.address, grpc::InsecureChannelCredentials()));
  if (CameraRate(*main_stub) < 0) return f;
  f.setup = Setup(*main_stub);
  f.camera_hz_before = CameraRate(*main_stub);  // after the setup: the camera has run a while
  f.events.assign(static_cast<size_t>(o.event_clients), 0);
  f.frames.assign(static_cast<size_t>(o.dds_subscribers), 0);

  std::atomic<bool> stop{false};
  std::mutex mutex;
  std::vector<std::thread> threads;
  const int clients = o.status_clients + o.find_clients + o.event_clients;
  for (int c = 0; c < clients; ++c) {
    threads.emplace_back([&, c] {
      auto stub = Gaze::NewStub(grpc::CreateChannel(o.address, grpc::InsecureChannelCredentials()));  // a client each
      if (c < o.status_clients) {
        for (auto next = Clock::now(); !stop; next += kStatusEvery) {
          std::this_thread::sleep_until(next);
          const auto start = Clock::now();
          grpc::ClientContext context;
          gaze::v1::Status status;
          const grpc::Status answer = stub->GetStatus(Deadline(&context, 10), {}, &status);
          const std::lock_guard lock(mutex);
          ++f.status_outcomes[gazectl::CodeName(answer.error_code())];
          if (answer.ok()) f.status_ms.push_back(Ms(start));
        }
      } else if (c < o.status_clients + o.find_clients) {
        while (!stop) {
          const auto start = Clock::now();
          gaze::v1::FindRequest request;
          request.set_word("load car");
          gaze::v1::FindResult found;
          grpc::ClientContext context;
          const grpc::Status answer = stub->Find(Deadline(&context, 60), request, &found);
          const std::lock_guard lock(mutex);
          ++f.find_outcomes[gazectl::CodeName(answer.error_code())];
          if (answer.ok()) f.find_ms.push_back(Ms(start));
        }
      } else {
        grpc::ClientContext context;
        auto reader = stub->Subscribe(Deadline(&context, static_cast<int>(o.seconds) + 60), gaze::v1::SubscribeRequest());
        long& received = f.events[static_cast<size_t>(c - o.status_clients - o.find_clients)];
        for (gaze::v1::Event e; !stop && reader->Read(&e);) ++received;
        context.TryCancel();
      }
    });
  }
  threads.emplace_back([&] {  // the robot pokes throughout
    for (auto next = Clock::now(); !stop; next += kPokeEvery) {
      std::this_thread::sleep_until(next);
      std::string id;
      const std::string outcome = Poke(*main_stub, &id);
      const std::lock_guard lock(mutex);
      ++f.poke_outcomes[outcome];
    }
  });
  const auto participant = [&](const std::string& name) {
    DdsOptions options;
    options.domain = o.domain;
    options.name = name;
    return std::make_unique<DdsParticipant>(options);
  };
  for (int s = 0; s < o.dds_subscribers; ++s) {
    threads.emplace_back([&, s] {  // a participant each, as separate processes would be
      const auto dds = participant("load_subscriber_" + std::to_string(s));
      TypedReader<sensor_msgs::msg::ImagePubSubType> reader(*dds, ImageTopic("left_eye"), FrameReaderQos());
      sensor_msgs::msg::Image image;
      while (!stop) f.frames[static_cast<size_t>(s)] += reader.Take(0.2, &image) ? 1 : 0;
    });
  }
  threads.emplace_back([&] {  // the perception loop's pace: a gaze state for each frame it finishes
    const auto dds = participant("load_gaze_state");
    TypedReader<gaze_msgs::msg::GazeStatePubSubType> reader(*dds, kGazeStateTopic, FrameReaderQos());
    gaze_msgs::msg::GazeState state;
    while (!stop) f.gaze_states += reader.Take(0.2, &state) ? 1 : 0;
  });
  const auto start = Clock::now();
  std::this_thread::sleep_for(std::chrono::duration<double>(o.seconds));
  f.camera_hz_under = CameraRate(*main_stub);
  stop = true;
  f.seconds = Ms(start) / 1000;
  for (std::thread& t : threads) t.join();
  return f;
}

std::string ServiceLoadReport(const ServiceLoadOptions& o, const ServiceLoadFigures& f) {
  std::string out;
  char line[400];
  const auto add = [&](const char* format, auto... values) {
    std::snprintf(line, sizeof line, format, values...);
    out += line;
  };
  const auto outcomes = [&](const std::map<std::string, int>& by) {
    for (const auto& [what, n] : by) add(" %s x%d", what.c_str(), n);
  };
  add("%.0f s against %s: %d status clients, %d find clients, %d event streams, %d DDS subscribers, poking (setup: %s)\n",
      f.seconds, o.address.c_str(), o.status_clients, o.find_clients, o.event_clients, o.dds_subscribers, f.setup.c_str());
  add("  GetStatus  %.0f calls/s, %s; outcomes:", f.status_ms.size() / f.seconds,
      gazectl::ToString(gazectl::Summarise(f.status_ms)).c_str());
  outcomes(f.status_outcomes);
  add("\n  Find       %.2f calls/s, %s; outcomes:", f.find_ms.size() / f.seconds,
      gazectl::ToString(gazectl::Summarise(f.find_ms)).c_str());
  outcomes(f.find_outcomes);
  out += "\n  pokes:";
  outcomes(f.poke_outcomes);
  long events = 0;
  for (const long e : f.events) events += e;
  add("\n  events received on %zu streams: %ld (%.0f a stream a second)\n", f.events.size(), events,
      f.events.empty() ? 0.0 : events / f.seconds / static_cast<double>(f.events.size()));
  out += "  DDS frames a subscriber a second:";
  for (const long n : f.frames) add(" %.1f", n / f.seconds);
  const long best = f.frames.empty() ? 0 : *std::max_element(f.frames.begin(), f.frames.end());
  add("\n  perception loop: %ld gaze states against %ld frames to the best-fed subscriber (%.2f)\n", f.gaze_states, best,
      best > 0 ? static_cast<double>(f.gaze_states) / static_cast<double>(best) : 0.0);
  add("  gazed's camera rate: %.1f Hz before the load (baseline), %.1f Hz under it (ratio %.2f)\n", f.camera_hz_before,
      f.camera_hz_under, f.camera_hz_under / f.camera_hz_before);
  return out;
}

}  // namespace gazed::testing
