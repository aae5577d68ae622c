// The verbs that steer and watch the gaze over gRPC: look, egomap, gaze, watch gaze.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "clients/grpc_call.h"
#include "clients/natural_order.h"
#include "clients/verbs.h"
#include "common/units.h"
#include "gaze/v1/gaze.grpc.pb.h"

namespace gazectl {
namespace {

void PrintGazeState(const gaze::v1::GazeState& s) {
  std::printf("gaze at t = %.3f s: azimuth %+.2f, elevation %+.2f deg; mode %s, eyes %s, neck %s\n", s.time_s(),
              s.gaze_azimuth_deg(), s.gaze_elevation_deg(), s.mode().c_str(), s.eyes_done() ? "done" : "moving",
              s.neck_done() ? "settled" : "moving");
  std::printf("  fixation point (%.3f, %.3f, %.3f) m, torso frame; target %s (%s)\n", s.fixation_x(), s.fixation_y(),
              s.fixation_z(), s.target().empty() ? "none" : s.target().c_str(), s.tracker_state().c_str());
  std::printf("  joints");
  for (int j = 0; j < s.joint_name_size(); ++j)
    std::printf(" %s %+.2f", s.joint_name(j).c_str() + 5, gazed::Deg(s.joint_position_rad(j)));  // drop "head/"
  std::printf(" deg\n  eye trajectory %.3f s, neck trajectory %.3f s, VOR gain %.2f\n", s.params().eye_trajectory_s(),
              s.params().neck_trajectory_s(), s.params().vor_gain());
}

// "12 s ago", "5 min ago", "3 h ago", "2 days ago": the wall clock, which a sim reset
// or a restart of gazed does not turn back as it does the robot clock.
std::string Ago(double seconds) {
  seconds = std::max(0.0, seconds);
  char text[32];
  if (seconds < 120) std::snprintf(text, sizeof text, "%.0f s ago", seconds);
  else if (seconds < 2 * 3600) std::snprintf(text, sizeof text, "%.0f min ago", seconds / 60);
  else if (seconds < 2 * 86400) std::snprintf(text, sizeof text, "%.0f h ago", seconds / 3600);
  else std::snprintf(text, sizeof text, "%.0f days ago", seconds / 86400);
  return text;
}

}  // namespace

int RunLook(const Args& args) {
  const LookArgs look = ParseLookArgs(args.rest);
  gaze::v1::LookAtRequest request;
  switch (look.kind) {
    case LookArgs::Kind::kDirection:
      request.mutable_direction()->set_azimuth_deg(look.a);
      request.mutable_direction()->set_elevation_deg(look.b);
      break;
    case LookArgs::Kind::kPixel:
      request.mutable_pixel()->set_u(look.a);
      request.mutable_pixel()->set_v(look.b);
      break;
    case LookArgs::Kind::kObject: request.set_egomap_target(look.object); break;
    case LookArgs::Kind::kPerson: request.set_person(true); break;
  }
  const auto channel = Connect(args);
  grpc::ClientContext context;
  SetDeadline(args, &context);
  gaze::v1::GazeState state;
  const grpc::Status result = gaze::v1::Gaze::NewStub(channel)->LookAt(&context, request, &state);
  if (!result.ok()) return ReportFailure(args, result, *channel);
  PrintGazeState(state);
  if (look.kind == LookArgs::Kind::kPerson && state.target() != "person") {
    std::printf("no face found there: the person is away or turned aside (gazectl snapshot shows the view)\n");
  }
  return 0;
}

int RunEgomap(const Args& args) {
  if (!args.rest.empty()) throw UsageError("egomap takes no arguments");
  const auto channel = Connect(args);
  grpc::ClientContext context;
  SetDeadline(args, &context);
  gaze::v1::Egomap map;
  const grpc::Status result = gaze::v1::Gaze::NewStub(channel)->GetEgomap(&context, {}, &map);
  if (!result.ok()) return ReportFailure(args, result, *channel);
  std::printf("egomap %s: %d entries (objects and the person), bins of %.1f deg\n", map.path().c_str(),
              map.entries_size(), map.bin_deg());
  std::vector<const gaze::v1::EgomapEntry*> entries;
  for (const gaze::v1::EgomapEntry& e : map.entries()) entries.push_back(&e);
  std::sort(entries.begin(), entries.end(), [](auto* a, auto* b) { return NaturalLess(a->target(), b->target()); });
  const double now = std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  const auto print = [now](const gaze::v1::EgomapEntry& e) {
    std::printf("  %-12s azimuth %+7.2f elevation %+7.2f deg (bin %d, %d), %.2f m, seen at %.2f s robot time%s%s\n",
                e.target().c_str(), e.azimuth_deg(), e.elevation_deg(), e.azimuth_bin(), e.elevation_bin(),
                e.distance_m(), e.seen_s(), e.seen_unix_s() > 0 ? (", " + Ago(now - e.seen_unix_s())).c_str() : "",
                e.present() ? "" : ", gone");
  };
  for (const gaze::v1::EgomapEntry* entry : entries) print(*entry);
  if (map.recent_fixations_size() > 0) {
    std::printf("recent fixations on nothing known, newest first (each kept %.0f s after its last sighting): %d\n",
                map.recent_keep_s(), map.recent_fixations_size());
    for (const gaze::v1::EgomapEntry& e : map.recent_fixations()) print(e);
  }
  return 0;
}

int RunGaze(const Args& args) {
  const GazeArgs gaze = ParseGazeArgs(args.rest);
  const auto channel = Connect(args);
  auto stub = gaze::v1::Gaze::NewStub(channel);
  if (gaze.eye_time_s || gaze.neck_time_s || gaze.vor_gain) {
    gaze::v1::GazeParams params, now;
    if (gaze.eye_time_s) params.set_eye_trajectory_s(*gaze.eye_time_s);
    if (gaze.neck_time_s) params.set_neck_trajectory_s(*gaze.neck_time_s);
    if (gaze.vor_gain) params.set_vor_gain(*gaze.vor_gain);
    grpc::ClientContext context;
    SetDeadline(args, &context);
    const grpc::Status result = stub->SetGazeParams(&context, params, &now);
    if (!result.ok()) return ReportFailure(args, result, *channel);
  }
  grpc::ClientContext context;
  SetDeadline(args, &context);
  gaze::v1::GazeState state;
  const grpc::Status result = stub->GetGazeState(&context, {}, &state);
  if (!result.ok()) return ReportFailure(args, result, *channel);
  PrintGazeState(state);
  return 0;
}

int RunWatchGaze(const Args& args) {
  const long count = ParseWatchGazeCount(args.rest);
  const auto channel = Connect(args);
  grpc::ClientContext context;
  if (count > 0) SetDeadline(args, &context);  // without --count: until interrupted
  gaze::v1::StreamGazeEventsRequest request;
  request.set_max_events(static_cast<uint32_t>(count));
  auto reader = gaze::v1::Gaze::NewStub(channel)->StreamGazeEvents(&context, request);
  long received = 0;
  for (gaze::v1::GazeEvent event; reader->Read(&event); ++received) {
    std::printf("%10.3f s  %-18s %s\n", event.time_s(), event.kind().c_str(), event.detail().c_str());
    std::fflush(stdout);
  }
  return FinishStream(args, reader->Finish(), received, count, "gaze events", *channel);
}

}  // namespace gazectl
