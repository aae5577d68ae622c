#include "gaze_service.h"

#include <google/protobuf/util/time_util.h>

#include "version.h"

namespace gazed {
namespace {

using google::protobuf::util::TimeUtil;

gaze::v1::ModuleStatus::State ToProto(ModuleState state) {
  switch (state) {
    case ModuleState::kStarting: return gaze::v1::ModuleStatus::STARTING;
    case ModuleState::kRunning: return gaze::v1::ModuleStatus::RUNNING;
    case ModuleState::kStopped: return gaze::v1::ModuleStatus::STOPPED;
    case ModuleState::kFailed: return gaze::v1::ModuleStatus::FAILED;
  }
  return gaze::v1::ModuleStatus::STATE_UNSPECIFIED;
}

}  // namespace

void ToStatusProto(const StatusSnapshot& snapshot, gaze::v1::Status* status) {
  status->set_version(kVersion);
  *status->mutable_start_time() = TimeUtil::NanosecondsToTimestamp(
      std::chrono::duration_cast<std::chrono::nanoseconds>(
          snapshot.start_time.time_since_epoch())
          .count());
  *status->mutable_uptime() = TimeUtil::NanosecondsToDuration(snapshot.uptime.count());
  status->set_frame_rate_hz(snapshot.frame_rate_hz);
  status->set_frames_processed(snapshot.frames_processed);
  for (const auto& module : snapshot.modules) {
    auto* out = status->add_modules();
    out->set_name(module.name);
    out->set_state(ToProto(module.state));
    out->set_detail(module.detail);
  }
  status->set_robot_source(snapshot.robot_source);
  auto* camera = status->mutable_camera();
  camera->set_source(snapshot.camera.source);
  camera->set_width(static_cast<uint32_t>(snapshot.camera.width));
  camera->set_height(static_cast<uint32_t>(snapshot.camera.height));
  camera->set_target_rate_hz(snapshot.camera.target_rate_hz);
  camera->set_topic(snapshot.camera.topic);
  camera->set_frame_id(snapshot.camera.frame_id);
  status->set_dds_domain(static_cast<uint32_t>(snapshot.dds_domain));
}

grpc::Status GazeService::GetStatus(grpc::ServerContext* /*context*/,
                                    const gaze::v1::GetStatusRequest* /*request*/,
                                    gaze::v1::Status* response) {
  ToStatusProto(board_.Snapshot(), response);
  return grpc::Status::OK;
}

}  // namespace gazed
