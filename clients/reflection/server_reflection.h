#pragma once

#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <google/protobuf/descriptor.h>
#include <google/protobuf/descriptor.pb.h>
#include <grpcpp/grpcpp.h>

#include "reflection/reflection_wire.pb.h"

namespace gazectl {

/// What a gRPC server says of itself through server reflection (grpc.reflection.v1alpha,
/// which gazed serves): the services it has and their descriptors, so a client can call a
/// method it was not compiled with. Each question is one short call, bounded by `deadline`.
class ServerReflection {
 public:
  ServerReflection(std::shared_ptr<grpc::Channel> channel, std::chrono::system_clock::time_point deadline);

  /// The full names of the services served, e.g. "gaze.v1.Gaze".
  grpc::Status ListServices(std::vector<std::string>* names);
  /// Loads the file that defines `symbol` (a service's full name) and every file it imports
  /// into pool(). NOT_FOUND if the server knows no such symbol.
  grpc::Status Load(const std::string& symbol);
  const google::protobuf::DescriptorPool& pool() const { return pool_; }

 private:
  grpc::Status Ask(const reflection::ServerReflectionRequest& request, reflection::ServerReflectionResponse* response);
  /// Builds `file` into pool_ after the files it imports; false if one is missing or bad.
  bool Build(const std::string& file);

  std::shared_ptr<grpc::Channel> channel_;
  std::chrono::system_clock::time_point deadline_;
  std::map<std::string, google::protobuf::FileDescriptorProto> received_;  ///< by file name
  google::protobuf::DescriptorPool pool_;
};

}  // namespace gazectl
