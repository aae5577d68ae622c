#include "clients/reflection/server_reflection.h"

#include "clients/reflection/raw_call.h"

namespace gazectl {
namespace {

constexpr char kMethod[] = "/grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo";

}  // namespace

ServerReflection::ServerReflection(std::shared_ptr<grpc::Channel> channel, std::chrono::system_clock::time_point deadline)
    : channel_(std::move(channel)), deadline_(deadline) {}

grpc::Status ServerReflection::Ask(const reflection::ServerReflectionRequest& request,
                                   reflection::ServerReflectionResponse* response) {
  std::string reply;
  if (grpc::Status status = RawCall(channel_, kMethod, request.SerializeAsString(), deadline_, &reply); !status.ok()) {
    return status;
  }
  if (!response->ParseFromString(reply)) return {grpc::StatusCode::INTERNAL, "the server's reflection answered nothing readable"};
  if (response->has_error_response()) {
    return {static_cast<grpc::StatusCode>(response->error_response().error_code()), response->error_response().error_message()};
  }
  return grpc::Status::OK;
}

grpc::Status ServerReflection::ListServices(std::vector<std::string>* names) {
  reflection::ServerReflectionRequest request;
  request.set_list_services("*");
  reflection::ServerReflectionResponse response;
  if (grpc::Status status = Ask(request, &response); !status.ok()) return status;
  for (const reflection::ServiceResponse& service : response.list_services_response().service()) {
    names->push_back(service.name());
  }
  return grpc::Status::OK;
}

grpc::Status ServerReflection::Load(const std::string& symbol) {
  reflection::ServerReflectionRequest request;
  request.set_file_containing_symbol(symbol);
  reflection::ServerReflectionResponse response;
  if (grpc::Status status = Ask(request, &response); !status.ok()) return status;
  std::string defining;
  for (const std::string& bytes : response.file_descriptor_response().file_descriptor_proto()) {
    google::protobuf::FileDescriptorProto file;
    if (!file.ParseFromString(bytes)) return {grpc::StatusCode::INTERNAL, "the server sent a descriptor that does not parse"};
    if (defining.empty()) defining = file.name();  // the defining file comes first, then its imports
    received_[file.name()] = std::move(file);
  }
  if (defining.empty() || !Build(defining)) {
    return {grpc::StatusCode::INTERNAL, "the server's descriptors of " + symbol + " are incomplete (an import is missing)"};
  }
  return grpc::Status::OK;
}

bool ServerReflection::Build(const std::string& file) {
  if (pool_.FindFileByName(file) != nullptr) return true;
  const auto found = received_.find(file);
  if (found == received_.end()) return false;
  for (const std::string& import : found->second.dependency()) {
    if (!Build(import)) return false;
  }
  return pool_.BuildFile(found->second) != nullptr;
}

}  // namespace gazectl
