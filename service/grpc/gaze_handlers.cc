// gaze.v1.Gaze's gaze calls: LookAt, the event stream, the gaze state, the egomap, the
// controller's run-time settings and the snapshot of what the gaze sees.
#include <algorithm>
#include <cmath>

#include <google/protobuf/util/time_util.h>

#include "common/units.h"
#include "service/grpc/call_deadline.h"
#include "service/grpc/gaze_handlers.h"
#include "service/grpc/gaze_state_proto.h"
#include "service/grpc/look_target_proto.h"
#include "service/grpc/poll_stream.h"
#include "service/grpc/snapshot_images.h"
#include "service/grpc/status_mapping.h"

namespace gazed {
namespace {

constexpr auto kDefaultLookDeadline = std::chrono::seconds(10);

const grpc::Status kNoRobot = Failure(grpc::StatusCode::FAILED_PRECONDITION,
                                      "no gaze: there is no robot (camera.source = sim or remote has one)", "NO_ROBOT");

}  // namespace

grpc::ServerUnaryReactor* GazeHandlers::LookAt(grpc::CallbackServerContext* context,
                                              const gaze::v1::LookAtRequest* request, gaze::v1::GazeState* response) {
  grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
  const grpc::Status refused = Guarded([&]() -> grpc::Status {
    if (look_ == nullptr) return kNoRobot;
    LookTarget target;
    if (const std::optional<LookTarget> named = LookTargetOf(*request)) {
      target = *named;
    } else if (request->target_case() == gaze::v1::LookAtRequest::kPerson) {
      if (!request->person()) {
        return Failure(grpc::StatusCode::INVALID_ARGUMENT, "person must be true to look at the person", "INVALID_TARGET",
                       "person");
      }
      target = PersonTarget{};
    } else {
      return Failure(grpc::StatusCode::INVALID_ARGUMENT, "LookAt needs a target: pixel, direction, egomap_target or person",
                     "NO_TARGET", "target");
    }
    // No server thread waits for the look: the reply goes out from the behaviour's thread.
    look_->Look(target, WorkDeadline(*context, kDefaultLookDeadline), [reactor, response](const LookBehaviour::Result& result) {
      if (const auto* snapshot = std::get_if<GazeSnapshot>(&result)) {
        ToGazeStateProto(*snapshot, response);
        reactor->Finish(grpc::Status::OK);
      } else {
        reactor->Finish(Guarded([&]() -> grpc::Status { throw std::get<GazeRequestError>(result); }));
      }
    });
    return grpc::Status::OK;
  });
  if (!refused.ok()) reactor->Finish(refused);
  return reactor;
}

grpc::Status GazeHandlers::StreamGazeEvents(grpc::ServerContext* context,
                                           const gaze::v1::StreamGazeEventsRequest* request,
                                           grpc::ServerWriter<gaze::v1::GazeEvent>* writer) {
  return Guarded([&]() -> grpc::Status {
    if (gaze_ == nullptr) return kNoRobot;
    uint64_t last = gaze_->events().count();
    return PollStream(context, writer, request->max_events(),
                      [&](std::chrono::steady_clock::time_point deadline) -> std::optional<gaze::v1::GazeEvent> {
                        const auto event = gaze_->events().WaitAfter(last, deadline);
                        if (!event) return std::nullopt;
                        last = event->count;
                        gaze::v1::GazeEvent out;
                        out.set_time_s(event->time_s);
                        out.set_kind(event->kind);
                        out.set_detail(event->detail);
                        return out;
                      });
  });
}

grpc::Status GazeHandlers::GetGazeState(const gaze::v1::GetGazeStateRequest*, gaze::v1::GazeState* response) {
  return Guarded([&]() -> grpc::Status {
    if (gaze_ == nullptr) return kNoRobot;
    ToGazeStateProto(gaze_->Snapshot(), response);
    return grpc::Status::OK;
  });
}

grpc::Status GazeHandlers::GetEgomap(const gaze::v1::GetEgomapRequest*, gaze::v1::Egomap* response) {
  return Guarded([&]() -> grpc::Status {
    if (gaze_ == nullptr) return kNoRobot;
    response->set_path(gaze_->egomap().path());
    response->set_bin_deg(Deg(gaze_->egomap().options().bin_rad));
    const Eigen::Vector3d& origin = gaze_->egomap().options().origin_Torso;
    response->set_origin_x(origin.x());
    response->set_origin_y(origin.y());
    response->set_origin_z(origin.z());
    response->set_recent_keep_s(gaze_->egomap().options().anonymous_keep_s);
    std::vector<tracking::EgomapEntry> entries = gaze_->EgomapEntries();
    std::sort(entries.begin(), entries.end(), [](const auto& a, const auto& b) { return a.seen_s > b.seen_s; });
    for (const tracking::EgomapEntry& e : entries) {
      const bool recent = tracking::Egomap::IsAnonymous(e.target);
      gaze::v1::EgomapEntry* out = recent ? response->add_recent_fixations() : response->add_entries();
      out->set_target(e.target);
      out->set_azimuth_deg(Deg(e.direction.azimuth_rad));
      out->set_elevation_deg(Deg(e.direction.elevation_rad));
      out->set_distance_m(e.distance_m);
      out->set_azimuth_bin(e.azimuth_bin);
      out->set_elevation_bin(e.elevation_bin);
      out->set_seen_unix_s(e.seen_unix_s);
      out->set_seen_s(e.seen_s);
      out->set_present(e.present);
    }
    return grpc::Status::OK;
  });
}

grpc::Status GazeHandlers::SetGazeParams(const gaze::v1::GazeParams* request, gaze::v1::GazeParams* response) {
  return Guarded([&]() -> grpc::Status {
    if (gaze_ == nullptr) return kNoRobot;
    auto field = [](bool has, double value) { return has ? std::optional<double>(value) : std::nullopt; };
    try {
      gaze_->SetParams(field(request->has_eye_trajectory_s(), request->eye_trajectory_s()),
                       field(request->has_neck_trajectory_s(), request->neck_trajectory_s()),
                       field(request->has_vor_gain(), request->vor_gain()));
    } catch (const std::invalid_argument& error) {
      return Failure(grpc::StatusCode::INVALID_ARGUMENT, error.what(), "INVALID_PARAMS");
    }
    ToParamsProto(gaze_->Snapshot(), response);
    return grpc::Status::OK;
  });
}

grpc::Status GazeHandlers::GetSnapshot(const gaze::v1::GetSnapshotRequest*, gaze::v1::Snapshot* response) {
  return Guarded([&]() -> grpc::Status {
    if (gaze_ == nullptr) return kNoRobot;
    const std::optional<GazeView> view = gaze_->LatestView();
    if (!view) {
      return Failure(grpc::StatusCode::FAILED_PRECONDITION,
                     "no stereo pair seen yet (since the start or the last sim reset): if the simulation is paused, "
                     "gazectl sim step --frames 1 takes one",
                     "NOT_READY");
    }
    response->set_time_s(view->time_s);
    *response->mutable_stamp() = google::protobuf::util::TimeUtil::NanosecondsToTimestamp(view->stamp_ns);
    response->set_frame_sequence(view->sequence);
    response->set_width(static_cast<uint32_t>(view->left_rgb.cols));
    response->set_height(static_cast<uint32_t>(view->left_rgb.rows));
    response->set_target(view->target);
    response->set_tracker_state(tracking::TrackerStateName(view->tracker_state));
    response->set_target_u(view->target_px.x);
    response->set_target_v(view->target_px.y);
    try {
      response->set_left_png(EncodePng(view->left_rgb));
      response->set_right_png(EncodePng(view->right_rgb));
      if (!view->attention_rgb.empty()) response->set_attention_png(EncodePng(view->attention_rgb));
      response->set_target_png(EncodePng(MarkTarget(*view)));
    } catch (const std::exception& error) {
      return Failure(grpc::StatusCode::INTERNAL, std::string("cannot encode the snapshot: ") + error.what(), "INTERNAL");
    }
    return grpc::Status::OK;
  });
}

}  // namespace gazed
