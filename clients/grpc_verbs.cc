// The verbs that ask gazed over gRPC: status, health, headpose.
#include <cstdio>

#include <google/protobuf/util/time_util.h>
#include <grpcpp/grpcpp.h>

#include "clients/grpc_call.h"
#include "clients/verbs.h"
#include "gaze/v1/gaze.grpc.pb.h"
#include "grpc/health/v1/health.grpc.pb.h"

namespace gazectl {

int RunStatus(const Args& args) {
  const auto channel = Connect(args);
  auto stub = gaze::v1::Gaze::NewStub(channel);
  grpc::ClientContext context;
  SetDeadline(args, &context);
  gaze::v1::Status status;
  const grpc::Status result = stub->GetStatus(&context, gaze::v1::GetStatusRequest(), &status);
  if (!result.ok()) return ReportFailure(args, result, *channel);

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

int RunHealth(const Args& args) {
  const auto channel = Connect(args);
  auto stub = grpc::health::v1::Health::NewStub(channel);
  grpc::ClientContext context;
  SetDeadline(args, &context);
  grpc::health::v1::HealthCheckResponse response;
  const grpc::Status result =
      stub->Check(&context, grpc::health::v1::HealthCheckRequest(), &response);
  if (!result.ok()) return ReportFailure(args, result, *channel);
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
  const auto channel = Connect(args);
  auto stub = gaze::v1::Gaze::NewStub(channel);
  if (options.follow == 0) {
    grpc::ClientContext context;
    SetDeadline(args, &context);
    gaze::v1::GetHeadPoseRequest request;
    request.set_camera(options.camera);
    gaze::v1::HeadPose pose;
    const grpc::Status result = stub->GetHeadPose(&context, request, &pose);
    if (!result.ok()) return ReportFailure(args, result, *channel);
    PrintHeadPose(pose);
    return 0;
  }
  grpc::ClientContext context;
  SetDeadline(args, &context);
  gaze::v1::StreamHeadPoseRequest request;
  request.set_camera(options.camera);
  request.set_max_poses(static_cast<uint32_t>(options.follow));
  auto reader = stub->StreamHeadPose(&context, request);
  long received = 0;
  for (gaze::v1::HeadPose pose; reader->Read(&pose); ++received) PrintHeadPose(pose);
  return FinishStream(args, reader->Finish(), received, options.follow, "head poses", *channel);
}

}  // namespace gazectl
