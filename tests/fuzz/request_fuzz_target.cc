// Every gaze.v1 request message through gazed's validation. An in-process gazed on the
// simulated robot takes, for each input, one call of the method the first byte picks,
// with the rest as its request, within a short deadline. A refused call must carry a
// canonical code, a message and an ErrorInfo reason; a request that parses is never
// INTERNAL or UNKNOWN; gazed must answer GetStatus after every input.
//
//   libFuzzer (scripts/fuzz.sh):  request_fuzzer [libFuzzer flags] CORPUS_DIR...
//   replay (ctest, any compiler): request_fuzz_replay tests/fuzz/corpus/request
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include <unistd.h>

#include <google/protobuf/descriptor.h>
#include <google/protobuf/message.h>
#include <grpcpp/grpcpp.h>

#include "clients/grpc_call.h"
#include "clients/reflection/raw_call.h"
#include "gaze/v1/gaze.grpc.pb.h"
#include "service/app/gazed_app.h"
#include "service/base/log.h"
#include "tests/support/subprocess.h"

namespace {

namespace pb = google::protobuf;

// Long enough for a refusal, short enough that a call that does work ends by its deadline.
constexpr auto kCallDeadline = std::chrono::milliseconds(200);

struct InProcessGazed {
  InProcessGazed() : state(std::filesystem::temp_directory_path() / ("gazed-fuzz-" + std::to_string(getpid()))) {
    std::filesystem::create_directories(state);
    gazed::Config config;
    config.grpc_address = "127.0.0.1:" + std::to_string(gazed::testing::FreePort());
    config.dds.domain = gazed::testing::PrivateDomain();
    config.egomap_path = (state / "egomap.sqlite").string();
    config.pokes_path = (state / "pokes.sqlite").string();
    gazed::SetLogLevel(gazed::LogLevel::kError);  // refusals are the point: no log line each
    app = std::make_unique<gazed::GazedApp>(config);
    channel = grpc::CreateChannel(config.grpc_address, grpc::InsecureChannelCredentials());
    service = pb::DescriptorPool::generated_pool()->FindServiceByName("gaze.v1.Gaze");
  }
  ~InProcessGazed() {
    app.reset();
    std::filesystem::remove_all(state);
  }

  std::filesystem::path state;
  std::unique_ptr<gazed::GazedApp> app;
  std::shared_ptr<grpc::Channel> channel;
  const pb::ServiceDescriptor* service = nullptr;
};

[[noreturn]] void Fail(const pb::MethodDescriptor& method, const grpc::Status& status, const char* why) {
  std::fprintf(stderr, "request fuzzing: %s: %s (code %d, reason '%s'): %s\n", method.name().c_str(), why,
               static_cast<int>(status.error_code()), gazectl::ReasonOf(status).reason.c_str(),
               status.error_message().c_str());
  std::abort();
}

// Made on the first input and stopped at exit, before the libraries it started are torn down.
InProcessGazed& Gazed() {
  static InProcessGazed* gazed = [] {
    auto* made = new InProcessGazed;
    std::atexit([] { delete &Gazed(); });
    return made;
  }();
  return *gazed;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  InProcessGazed& gazed = Gazed();
  if (size == 0) return 0;
  const pb::MethodDescriptor& method = *gazed.service->method(data[0] % gazed.service->method_count());
  const std::string request(reinterpret_cast<const char*>(data + 1), size - 1);
  std::unique_ptr<pb::Message> parsed(pb::MessageFactory::generated_factory()->GetPrototype(method.input_type())->New());
  const bool parses = parsed->ParseFromString(request);

  std::string reply;
  const grpc::Status status = gazectl::RawCall(gazed.channel, "/gaze.v1.Gaze/" + method.name(), request,
                                               std::chrono::system_clock::now() + kCallDeadline, &reply);
  const grpc::StatusCode code = status.error_code();
  if (code == grpc::StatusCode::UNKNOWN) Fail(method, status, "UNKNOWN is no canonical answer");
  if (parses && !status.ok() && code != grpc::StatusCode::DEADLINE_EXCEEDED && code != grpc::StatusCode::CANCELLED) {
    if (code == grpc::StatusCode::INTERNAL) Fail(method, status, "a request that parses met an internal error");
    if (status.error_message().empty()) Fail(method, status, "refused without a message");
    if (gazectl::ReasonOf(status).reason.empty()) Fail(method, status, "refused without an ErrorInfo reason");
  }
  std::string status_reply;
  const grpc::Status alive = gazectl::RawCall(gazed.channel, "/gaze.v1.Gaze/GetStatus", "",
                                              std::chrono::system_clock::now() + std::chrono::seconds(5), &status_reply);
  if (!alive.ok()) Fail(method, alive, "gazed stopped answering GetStatus after this request");
  return 0;
}
