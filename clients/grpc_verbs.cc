// The verbs that ask gazed over gRPC.
#include <charconv>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <iostream>

#include <google/protobuf/util/time_util.h>
#include <grpcpp/grpcpp.h>

#include "gaze/v1/gaze.grpc.pb.h"
#include "grpc/health/v1/health.grpc.pb.h"
#include "grpc_call.h"
#include "verbs.h"

namespace gazectl {

std::shared_ptr<grpc::Channel> Connect(const Args& args) {
  return grpc::CreateChannel(args.address, grpc::InsecureChannelCredentials());
}

void SetDeadline(const Args& args, grpc::ClientContext* context) {
  context->set_deadline(std::chrono::system_clock::now() +
                        std::chrono::microseconds(static_cast<int64_t>(args.timeout_s * 1e6)));
}

int ReportFailure(const Args& args, const grpc::Status& status) {
  if (status.error_code() == grpc::StatusCode::UNAVAILABLE ||
      status.error_code() == grpc::StatusCode::DEADLINE_EXCEEDED) {
    std::fprintf(stderr,
                 "gazectl: cannot reach gazed at %s within %g s (%s): is it running? "
                 "(--address sets where to look)\n",
                 args.address.c_str(), args.timeout_s, status.error_message().c_str());
  } else {
    static constexpr const char* kCodes[] = {
        "OK", "CANCELLED", "UNKNOWN", "INVALID_ARGUMENT", "DEADLINE_EXCEEDED", "NOT_FOUND",
        "ALREADY_EXISTS", "PERMISSION_DENIED", "RESOURCE_EXHAUSTED", "FAILED_PRECONDITION",
        "ABORTED", "OUT_OF_RANGE", "UNIMPLEMENTED", "INTERNAL", "UNAVAILABLE", "DATA_LOSS",
        "UNAUTHENTICATED"};
    const int code = static_cast<int>(status.error_code());
    std::fprintf(stderr, "gazectl: gazed at %s answered %s: %s\n", args.address.c_str(),
                 code >= 0 && code <= 16 ? kCodes[code] : "an unknown code", status.error_message().c_str());
  }
  return 1;
}

int RunStatus(const Args& args) {
  auto stub = gaze::v1::Gaze::NewStub(Connect(args));
  grpc::ClientContext context;
  SetDeadline(args, &context);
  gaze::v1::Status status;
  const grpc::Status result = stub->GetStatus(&context, gaze::v1::GetStatusRequest(), &status);
  if (!result.ok()) return ReportFailure(args, result);

  using google::protobuf::util::TimeUtil;
  std::printf("gazed %s at %s\n", status.version().c_str(), args.address.c_str());
  std::printf("  started     %s (up %.1f s)\n", TimeUtil::ToString(status.start_time()).c_str(),
              static_cast<double>(TimeUtil::DurationToMilliseconds(status.uptime())) / 1000.0);
  std::printf("  robot       %s\n", status.robot_source().c_str());
  for (const auto& camera : status.cameras()) {
    std::printf("  camera      %s %ux%u, %.1f Hz measured / %.1f Hz target, %llu frames\n",
                camera.source().c_str(), camera.width(), camera.height(), camera.frame_rate_hz(),
                camera.target_rate_hz(), static_cast<unsigned long long>(camera.frames()));
    std::printf("    on        %s (DDS domain %u, frame %s)\n", camera.topic().c_str(),
                status.dds_domain(), camera.frame_id().c_str());
  }
  std::printf("  modules\n");
  for (const auto& module : status.modules()) {
    std::printf("    %-10s %-9s %s\n", module.name().c_str(),
                gaze::v1::ModuleStatus::State_Name(module.state()).c_str(),
                module.detail().c_str());
  }
  return 0;
}

int RunSim(const Args& args) {
  auto stub = gaze::v1::Gaze::NewStub(Connect(args));
  grpc::ClientContext context;
  SetDeadline(args, &context);
  gaze::v1::SimClock clock;
  grpc::Status result;
  const std::string action = args.rest.empty() ? "" : args.rest[0];
  if (action == "time" && args.rest.size() == 1) {
    result = stub->GetSimClock(&context, {}, &clock);
  } else if (action == "pause" && args.rest.size() == 1) {
    result = stub->PauseSim(&context, {}, &clock);
  } else if (action == "resume" && args.rest.size() == 1) {
    result = stub->ResumeSim(&context, {}, &clock);
  } else if (action == "reset" && args.rest.size() == 1) {
    result = stub->ResetSim(&context, {}, &clock);
  } else if (action == "step" && args.rest.size() == 2) {
    gaze::v1::StepSimRequest request;
    const std::string& text = args.rest[1];
    unsigned long steps = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), steps);
    if (error != std::errc() || end != text.data() + text.size() || steps > UINT32_MAX) {
      throw UsageError("sim step: '" + text + "' is not a number of steps");
    }
    request.set_steps(static_cast<uint32_t>(steps));
    result = stub->StepSim(&context, request, &clock);
  } else {
    throw UsageError("sim needs one of: pause, resume, step N, time, reset");
  }
  if (!result.ok()) return ReportFailure(args, result);
  std::printf("sim time %.3f s, %llu steps of %g s, %s (mode %s), real-time factor %.2f\n",
              clock.sim_time_s(), static_cast<unsigned long long>(clock.physics_steps()),
              clock.step_size_s(), clock.paused() ? "paused" : "running", clock.mode().c_str(),
              clock.real_time_factor());
  return 0;
}

int RunHealth(const Args& args) {
  auto stub = grpc::health::v1::Health::NewStub(Connect(args));
  grpc::ClientContext context;
  SetDeadline(args, &context);
  grpc::health::v1::HealthCheckResponse response;
  const grpc::Status result =
      stub->Check(&context, grpc::health::v1::HealthCheckRequest(), &response);
  if (!result.ok()) return ReportFailure(args, result);
  std::printf("%s\n",
              grpc::health::v1::HealthCheckResponse::ServingStatus_Name(response.status()).c_str());
  return response.status() == grpc::health::v1::HealthCheckResponse::SERVING ? 0 : 1;
}

namespace {

void PrintHeadPose(const gaze::v1::HeadPose& p) {
  if (!p.tracked()) {
    std::printf("%s frame %llu: no head\n", p.camera().c_str(), static_cast<unsigned long long>(p.frame_sequence()));
    return;
  }
  const gaze::v1::FlatTrackCoordinates& c = p.flat_track();
  std::printf("%s frame %llu: yaw %+.1f pitch %+.1f roll %+.1f deg%s, confidence %.2f%s | flat-track x %.1f y %.1f "
              "z %.2f theta %+.3f sx %+.3f sy %+.3f\n",
              p.camera().c_str(), static_cast<unsigned long long>(p.frame_sequence()), p.yaw_deg(), p.pitch_deg(),
              p.roll_deg(), p.oriented() ? "" : p.held() ? " (held: the last orientation)" : " (roll only: no frontal view yet)",
              p.confidence(),
              p.reinitialised() ? ", re-initialised" : "", c.x(), c.y(), c.z(), c.theta(), c.sx(), c.sy());
}

}  // namespace

int RunHeadPose(const Args& args) {
  const HeadPoseArgs options = ParseHeadPoseArgs(args.rest);
  auto stub = gaze::v1::Gaze::NewStub(Connect(args));
  if (options.follow == 0) {
    grpc::ClientContext context;
    SetDeadline(args, &context);
    gaze::v1::GetHeadPoseRequest request;
    request.set_camera(options.camera);
    gaze::v1::HeadPose pose;
    const grpc::Status result = stub->GetHeadPose(&context, request, &pose);
    if (!result.ok()) return ReportFailure(args, result);
    PrintHeadPose(pose);
    return 0;
  }
  grpc::ClientContext context;
  gaze::v1::StreamHeadPoseRequest request;
  request.set_camera(options.camera);
  request.set_max_poses(static_cast<uint32_t>(options.follow));
  auto reader = stub->StreamHeadPose(&context, request);
  for (gaze::v1::HeadPose pose; reader->Read(&pose);) PrintHeadPose(pose);
  const grpc::Status result = reader->Finish();
  return result.ok() ? 0 : ReportFailure(args, result);
}

}  // namespace gazectl
