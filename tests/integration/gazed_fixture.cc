#include "tests/integration/gazed_fixture.h"

#include <signal.h>

#include <chrono>
#include <thread>
#include <utility>

#include "grpc/health/v1/health.grpc.pb.h"

namespace gazed::testing {

GazedProcess::GazedProcess(std::vector<std::string> extra_args)
    : GazedProcess("127.0.0.1:" + std::to_string(FreePort()), PrivateDomain(), std::move(extra_args)) {}

GazedProcess::GazedProcess(std::string address, int domain, std::vector<std::string> extra_args)
    : address_(std::move(address)), domain_(domain) {
  // The generated test scene unless the test asks for the simulated robot; nothing kept in
  // the user's state directory unless the test names a file.
  std::vector<std::string> argv = {GAZED_BINARY, "--grpc-address", address_, "--dds-domain", std::to_string(domain_),
                                   "--set", "camera.source=test_scene", "--set", "egomap.path=:memory:",
                                   "--set", "pokes.path=:memory:"};
  argv.insert(argv.end(), extra_args.begin(), extra_args.end());
  process_ = std::make_unique<Subprocess>(argv);
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (!serving_ && std::chrono::steady_clock::now() < give_up && !process_->Wait({})) {
    // A new channel per probe, as a starting client would: a channel refused while gazed
    // was still starting waits out gRPC's reconnect backoff before it tries again.
    channel_ = grpc::CreateChannel(address_, grpc::InsecureChannelCredentials());
    auto health = grpc::health::v1::Health::NewStub(channel_);
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::milliseconds(500));
    grpc::health::v1::HealthCheckResponse response;
    serving_ = health->Check(&context, {}, &response).ok() &&
               response.status() == grpc::health::v1::HealthCheckResponse::SERVING;
    if (!serving_) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

GazedProcess::~GazedProcess() {
  process_->Signal(SIGTERM);
  process_->Wait(std::chrono::seconds(10));
}

bool AwaitStereoPair(gaze::v1::Gaze::Stub& stub, std::chrono::milliseconds within, gaze::v1::Snapshot* snapshot) {
  const auto give_up = std::chrono::steady_clock::now() + within;
  gaze::v1::Snapshot got;
  for (;;) {
    grpc::ClientContext context;
    context.set_deadline(std::chrono::system_clock::now() + std::chrono::seconds(5));
    if (stub.GetSnapshot(&context, gaze::v1::GetSnapshotRequest(), &got).ok()) break;
    if (std::chrono::steady_clock::now() >= give_up) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (snapshot != nullptr) *snapshot = std::move(got);
  return true;
}

}  // namespace gazed::testing
