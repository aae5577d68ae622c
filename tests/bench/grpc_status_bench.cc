// Unary GetStatus round trips on loopback, against the standard health Check measured in
// the same run as the baseline. Starts gazed's own gRPC server in this process (or, with
// --address, measures a running gazed).
//
//   grpc_status_bench [--calls N] [--address HOST:PORT]
#include <chrono>
#include <cstdio>
#include <functional>
#include <string>

#include <grpcpp/grpcpp.h>

#include "clients/latency_stats.h"
#include "gaze/v1/gaze.grpc.pb.h"
#include "grpc/health/v1/health.grpc.pb.h"
#include "service/grpc/gaze_service.h"
#include "service/grpc/grpc_server.h"

namespace {

gazectl::LatencySummary Measure(int calls, const std::function<bool()>& call) {
  std::vector<double> samples;
  samples.reserve(static_cast<size_t>(calls));
  for (int i = 0; i < calls + calls / 10; ++i) {  // the first tenth warms up
    const auto start = std::chrono::steady_clock::now();
    if (!call()) {
      std::fprintf(stderr, "grpc_status_bench: call %d failed\n", i);
      std::exit(1);
    }
    if (i >= calls / 10) {
      samples.push_back(std::chrono::duration<double, std::milli>(
                            std::chrono::steady_clock::now() - start).count());
    }
  }
  return gazectl::Summarise(std::move(samples));
}

}  // namespace

int main(int argc, char** argv) {
  int calls = 10000;
  std::string address;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--calls") calls = std::stoi(argv[i + 1]);
    else if (flag == "--address") address = argv[i + 1];
  }

  std::unique_ptr<gazed::StatusBoard> board;
  std::unique_ptr<gazed::GazeService> service;
  std::unique_ptr<gazed::GrpcServer> server;
  if (address.empty()) {
    board = std::make_unique<gazed::StatusBoard>(
        std::vector<gazed::CameraReport>{{"test_scene", 320, 240, 30, "rt/gazed/camera/image_raw",
                                          "camera_optical_frame"}},
        0, "none");
    board->SetModule("camera", gazed::ModuleState::kRunning, "test_scene 320x240");
    service = std::make_unique<gazed::GazeService>(gazed::GazeService::Cores{*board});
    server = std::make_unique<gazed::GrpcServer>(
        "127.0.0.1:0", std::vector<gazed::ServedService>{{"gaze.v1.Gaze", service.get()}});
    address = "127.0.0.1:" + std::to_string(server->port());
  }
  auto channel = grpc::CreateChannel(address, grpc::InsecureChannelCredentials());
  auto gaze = gaze::v1::Gaze::NewStub(channel);
  auto health = grpc::health::v1::Health::NewStub(channel);

  const auto status = Measure(calls, [&] {
    grpc::ClientContext context;
    gaze::v1::Status reply;
    return gaze->GetStatus(&context, {}, &reply).ok();
  });
  const auto baseline = Measure(calls, [&] {
    grpc::ClientContext context;
    grpc::health::v1::HealthCheckResponse reply;
    return health->Check(&context, {}, &reply).ok();
  });
  std::printf("gRPC unary on loopback, %d calls each (%s)\n", calls, address.c_str());
  std::printf("  GetStatus     %s\n", gazectl::ToString(status).c_str());
  std::printf("  Health.Check  %s  (baseline)\n", gazectl::ToString(baseline).c_str());
  std::printf("  ratio GetStatus/Check: median %.2f, p99 %.2f\n",
              status.median_ms / baseline.median_ms, status.p99_ms / baseline.p99_ms);
  return 0;
}
