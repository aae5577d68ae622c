#pragma once

#include <chrono>
#include <memory>
#include <string>

#include <grpcpp/grpcpp.h>

namespace gazectl {

/// One call of `method` ("/package.Service/Method") with a serialized request, whatever its
/// kind: the request goes out, the first reply (if any) comes back into `reply`, and a
/// stream is then cancelled. Returns the call's status, OK for a stream that replied; all
/// within `deadline`. For clients that know a method only by name (call, reflection, fuzzing).
grpc::Status RawCall(const std::shared_ptr<grpc::Channel>& channel, const std::string& method, const std::string& request,
                     std::chrono::system_clock::time_point deadline, std::string* reply);

}  // namespace gazectl
