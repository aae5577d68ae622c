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

grpc::Status GazeService::WithSim(const std::function<SimClockReport(SimClock&)>& action,
                                  gaze::v1::SimClock* response) {
  if (sim_ == nullptr) {
    return {grpc::StatusCode::FAILED_PRECONDITION,
            "no sim clock: the robot is not simulated in this process (camera.source = sim has one)"};
  }
  try {
    const SimClockReport clock = action(*sim_);
    response->set_sim_time_s(clock.sim_time_s);
    response->set_physics_steps(clock.physics_steps);
    response->set_step_size_s(clock.physics_step_s);
    response->set_paused(clock.paused);
    response->set_mode(clock.mode);
    response->set_real_time_factor(clock.real_time_factor);
    return grpc::Status::OK;
  } catch (...) {
    return StatusOfCurrentException();
  }
}

grpc::Status GazeService::GetSimClock(grpc::ServerContext*, const gaze::v1::GetSimClockRequest*,
                                      gaze::v1::SimClock* response) {
  return Guarded([&]() -> grpc::Status {
    return WithSim([](SimClock& sim) { return sim.Clock(); }, response);
  });
}

grpc::Status GazeService::PauseSim(grpc::ServerContext*, const gaze::v1::PauseSimRequest*,
                                   gaze::v1::SimClock* response) {
  return Guarded([&]() -> grpc::Status {
    return WithSim([](SimClock& sim) { return sim.Pause(); }, response);
  });
}

grpc::Status GazeService::ResumeSim(grpc::ServerContext*, const gaze::v1::ResumeSimRequest*,
                                    gaze::v1::SimClock* response) {
  return Guarded([&]() -> grpc::Status {
    return WithSim([](SimClock& sim) { return sim.Resume(); }, response);
  });
}

grpc::Status GazeService::StepSim(grpc::ServerContext*, const gaze::v1::StepSimRequest* request,
                                  gaze::v1::SimClock* response) {
  return Guarded([&]() -> grpc::Status {
    return WithSim([request](SimClock& sim) { return sim.Step(request->steps()); }, response);
  });
}

grpc::Status GazeService::ResetSim(grpc::ServerContext*, const gaze::v1::ResetSimRequest*,
                                   gaze::v1::SimClock* response) {
  return Guarded([&]() -> grpc::Status {
    return WithSim([this](SimClock& sim) {
      const SimClockReport clock = sim.Reset();
      if (gaze_ != nullptr) gaze_->Reset();  // its clock, targets and motions were the old world's
      return clock;
    }, response);
  });
}

}  // namespace gazed
