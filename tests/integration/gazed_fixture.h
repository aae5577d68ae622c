#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include <grpcpp/grpcpp.h>

#include "gaze/v1/gaze.grpc.pb.h"

#include "tests/support/subprocess.h"

namespace gazed::testing {

/// The real gazed binary on a free port and a private DDS domain, started as a user
/// would, and waited for until its health service says SERVING.
class GazedProcess {
 public:
  /// Runs the generated test scene; `extra_args` are appended to the command line and
  /// override that (e.g. {"--set", "camera.source=sim"}).
  explicit GazedProcess(std::vector<std::string> extra_args = {});
  /// ... on `address` and DDS `domain`: the same service restarted, where its clients
  /// knew it.
  GazedProcess(std::string address, int domain, std::vector<std::string> extra_args);
  /// Stops gazed with SIGTERM, as an operator would, so it leaves no shared memory behind.
  ~GazedProcess();

  const std::string& address() const { return address_; }
  int domain() const { return domain_; }
  Subprocess& process() { return *process_; }
  std::shared_ptr<grpc::Channel> channel() const { return channel_; }

  /// True once the health service answered SERVING (within 20 s of start).
  bool serving() const { return serving_; }

 private:
  std::string address_;
  int domain_;
  std::unique_ptr<Subprocess> process_;
  std::shared_ptr<grpc::Channel> channel_;
  bool serving_ = false;
};

/// Waits up to `within` until gazed's gaze has processed a stereo pair (GetSnapshot
/// answers: before the first pair it refuses); that pair's snapshot in `snapshot` if given.
/// False if none came in time.
bool AwaitStereoPair(gaze::v1::Gaze::Stub& stub, std::chrono::milliseconds within,
                     gaze::v1::Snapshot* snapshot = nullptr);

}  // namespace gazed::testing
