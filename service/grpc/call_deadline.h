#pragma once

#include <algorithm>
#include <chrono>

#include <grpcpp/grpcpp.h>

namespace gazed {

/// How long a long call (LookAt, Find) may work: the call's own deadline less the time to
/// get the answer back on a loaded machine (a twentieth, at least 100 ms), so the client
/// hears why it ended; `fallback` for a call without one.
inline std::chrono::steady_clock::time_point WorkDeadline(const grpc::CallbackServerContext& context,
                                                          std::chrono::system_clock::duration fallback) {
  std::chrono::system_clock::duration wait = fallback;
  if (context.deadline() != std::chrono::system_clock::time_point::max()) {
    const auto left = context.deadline() - std::chrono::system_clock::now();
    wait = left - std::max<std::chrono::system_clock::duration>(std::chrono::milliseconds(100), left / 20);
  }
  return std::chrono::steady_clock::now() + wait;
}

}  // namespace gazed
