#include "clients/reflection/server_reflection.h"

#include <grpcpp/generic/generic_stub.h>

namespace gazectl {
namespace {

constexpr char kMethod[] = "/grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo";

grpc::ByteBuffer Serialized(const google::protobuf::Message& message) {
  const std::string bytes = message.SerializeAsString();
  grpc::Slice slice(bytes);
  return grpc::ByteBuffer(&slice, 1);
}

bool Parse(const grpc::ByteBuffer& buffer, google::protobuf::Message* message) {
  std::vector<grpc::Slice> slices;
  if (!buffer.Dump(&slices).ok()) return false;
  std::string bytes;
  for (const grpc::Slice& s : slices) bytes.append(reinterpret_cast<const char*>(s.begin()), s.size());
  return message->ParseFromString(bytes);
}

}  // namespace

ServerReflection::ServerReflection(std::shared_ptr<grpc::Channel> channel, std::chrono::system_clock::time_point deadline)
    : channel_(std::move(channel)), deadline_(deadline) {}

grpc::Status ServerReflection::Ask(const reflection::ServerReflectionRequest& request,
                                   reflection::ServerReflectionResponse* response) {
  // One request and its answer on the bidirectional stream, step by step on a queue.
  grpc::CompletionQueue queue;
  grpc::GenericStub stub(channel_);
  grpc::ClientContext context;
  context.set_deadline(deadline_);
  const std::unique_ptr<grpc::GenericClientAsyncReaderWriter> call = stub.PrepareCall(&context, kMethod, &queue);
  int step = 0;
  const auto next = [&queue, &step]() {
    void* tag = nullptr;
    bool ok = false;
    return queue.Next(&tag, &ok) && ok && tag == &step;
  };
  grpc::ByteBuffer received;
  call->StartCall(&step);
  bool answered = next();
  if (answered) {
    call->Write(Serialized(request), &step);
    answered = next();
  }
  if (answered) {
    call->Read(&received, &step);
    answered = next();
  }
  if (answered) {
    call->WritesDone(&step);
    next();
  }
  grpc::Status status;
  call->Finish(&status, &step);
  next();
  queue.Shutdown();
  void* tag = nullptr;
  for (bool ok = false; queue.Next(&tag, &ok);) {
  }
  if (!status.ok()) return status;
  if (!answered || !Parse(received, response)) {
    return {grpc::StatusCode::INTERNAL, "the server's reflection answered nothing readable"};
  }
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
