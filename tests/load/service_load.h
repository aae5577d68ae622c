#pragma once

#include <map>
#include <string>
#include <vector>

namespace gazed::testing {

/// What ServiceLoad puts on a running gazed on the simulated robot's default scene.
struct ServiceLoadOptions {
  std::string address = "127.0.0.1:50051";
  int domain = 0;
  double seconds = 60;
  int status_clients = 70, find_clients = 10, event_clients = 20, dds_subscribers = 10;
};

/// What the load met.
struct ServiceLoadFigures {
  double seconds = 0;                       // wall time under load
  std::string setup;                        // the setup poke's id and stage
  std::vector<double> status_ms, find_ms;   // latency of each call that succeeded
  std::map<std::string, int> status_outcomes, find_outcomes;  // by status code
  std::map<std::string, int> poke_outcomes;                   // by stage, and why if not done
  std::vector<long> events;                 // events received, per Subscribe stream
  std::vector<long> frames;                 // left-eye frames received, per DDS subscriber
  long gaze_states = 0;                     // the perception loop's states received meanwhile (one per frame it finished)
  double camera_hz_before = -1, camera_hz_under = -1;  // gazed's own camera rate; -1: no gazed
};

/// 100 gRPC clients at once (by default 70 polling status at 20 Hz, as dashboards do, 10
/// finding by name back to back, 20 on the event stream) and 10 DDS frame subscribers while
/// the robot pokes the car every 10 s. First pokes the car and names it "load car" three
/// times, for the finds. Blocks for `seconds`.
ServiceLoadFigures ServiceLoad(const ServiceLoadOptions& options);

/// The figures in lines a person reads: calls/s and latency of status and find, outcomes,
/// events, frames a subscriber a second, the loop against the camera, gazed's camera rate.
std::string ServiceLoadReport(const ServiceLoadOptions& options, const ServiceLoadFigures& figures);

}  // namespace gazed::testing
