#include "service/grpc/gaze_service.h"
#include "service/grpc/status_mapping.h"

#include <google/protobuf/util/time_util.h>

#include "service/base/version.h"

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
  for (const CameraReport& report : snapshot.cameras) {
    auto* camera = status->add_cameras();
    camera->set_source(report.source);
    camera->set_width(static_cast<uint32_t>(report.width));
    camera->set_height(static_cast<uint32_t>(report.height));
    camera->set_target_rate_hz(report.target_rate_hz);
    camera->set_topic(report.topic);
    camera->set_frame_id(report.frame_id);
    camera->set_frame_rate_hz(report.frame_rate_hz);
    camera->set_frames(report.frames);
  }
  status->set_dds_domain(static_cast<uint32_t>(snapshot.dds_domain));
}

grpc::Status GazeService::GetStatus(grpc::ServerContext* /*context*/,
                                    const gaze::v1::GetStatusRequest* /*request*/,
                                    gaze::v1::Status* response) {
  return Guarded([&]() -> grpc::Status {
    ToStatusProto(board_.Snapshot(), response);
    return grpc::Status::OK;
  });
}

}  // namespace gazed
