// `gazectl sim`: the simulated robot's clock over gRPC.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string>

#include "clients/grpc_call.h"
#include "clients/verbs.h"
#include "gaze/v1/gaze.grpc.pb.h"

namespace gazectl {
namespace {

// "running in real time (sim.mode realtime), real-time factor 1.00" or "paused; resumes as
// fast as it can (sim.mode fast)". The mode is the configured pace, which a pause leaves as
// it is; sim.mode paused only starts it paused, and it then runs as fast as it can.
std::string ClockState(const gaze::v1::SimClock& clock) {
  const std::string pace = clock.mode() == "realtime" ? "in real time" : "as fast as it can";
  const std::string mode = " (sim.mode " + clock.mode() + ")";
  if (clock.paused()) return "paused; resumes " + pace + mode;
  char factor[48];
  std::snprintf(factor, sizeof factor, ", real-time factor %.2f", clock.real_time_factor());
  return "running " + pace + mode + factor;
}

// Physics steps per camera frame, as the simulated robot counts them: it renders both eyes
// every round(1 / (camera rate x step size)) steps. Nothing after saying why it could not ask.
std::optional<uint32_t> StepsPerFrame(const Args& args, gaze::v1::Gaze::Stub& stub, grpc::Channel& channel) {
  grpc::ClientContext clock_context, status_context;
  SetDeadline(args, &clock_context);
  SetDeadline(args, &status_context);
  gaze::v1::SimClock clock;
  gaze::v1::Status status;
  grpc::Status result = stub.GetSimClock(&clock_context, {}, &clock);
  if (result.ok()) result = stub.GetStatus(&status_context, {}, &status);
  if (!result.ok()) {
    ReportFailure(args, result, channel);
    return std::nullopt;
  }
  if (status.cameras().empty() || status.cameras(0).target_rate_hz() <= 0) {
    throw std::runtime_error("gazed reports no camera rate: step physics steps instead (sim step N)");
  }
  const double rate_hz = status.cameras(0).target_rate_hz();
  const long steps = std::max(1L, std::lround(1 / (rate_hz * clock.step_size_s())));
  std::printf("a frame every %ld steps of %g s (cameras at %g Hz of sim time)\n", steps, clock.step_size_s(), rate_hz);
  return static_cast<uint32_t>(steps);
}

}  // namespace

int RunSim(const Args& args) {
  const SimArgs sim = ParseSimArgs(args.rest);
  const auto channel = Connect(args);
  auto stub = gaze::v1::Gaze::NewStub(channel);
  gaze::v1::StepSimRequest step;
  step.set_steps(sim.steps);
  if (sim.frames > 0) {
    const std::optional<uint32_t> per_frame = StepsPerFrame(args, *stub, *channel);
    if (!per_frame) return 1;
    step.set_steps(sim.frames * *per_frame);
  }
  grpc::ClientContext context;
  SetDeadline(args, &context);
  gaze::v1::SimClock clock;
  grpc::Status result;
  if (sim.action == "time") result = stub->GetSimClock(&context, {}, &clock);
  else if (sim.action == "pause") result = stub->PauseSim(&context, {}, &clock);
  else if (sim.action == "resume") result = stub->ResumeSim(&context, {}, &clock);
  else if (sim.action == "reset") result = stub->ResetSim(&context, {}, &clock);
  else if (sim.action == "person-poke") {
    gaze::v1::PersonPokeRequest poke;
    poke.set_object(sim.object);
    if (sim.direction_deg) poke.set_direction_deg(*sim.direction_deg);
    result = stub->PersonPoke(&context, poke, &clock);
    if (result.ok()) std::printf("the person pokes %s\n", sim.object.c_str());
  }
  else if (sim.action == "place") {
    gaze::v1::PlaceSimObjectRequest place;
    place.set_object(sim.object);
    if (sim.x_m) place.mutable_table()->set_x(*sim.x_m);
    if (sim.x_m) place.mutable_table()->set_y(*sim.y_m);
    if (!sim.x_m) place.set_away(true);
    result = stub->PlaceSimObject(&context, place, &clock);
    if (result.ok()) std::printf("%s %s\n", sim.object.c_str(), sim.x_m ? "moved" : "taken away");
  }
  else result = stub->StepSim(&context, step, &clock);
  if (!result.ok()) return ReportFailure(args, result, *channel);
  std::printf("sim time %.3f s, %llu steps of %g s, %s\n", clock.sim_time_s(),
              static_cast<unsigned long long>(clock.physics_steps()), clock.step_size_s(), ClockState(clock).c_str());
  return 0;
}

}  // namespace gazectl
