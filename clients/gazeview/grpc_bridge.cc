#include "clients/gazeview/grpc_bridge.h"

#include <chrono>
#include <utility>

#include <google/protobuf/descriptor.h>
#include <google/protobuf/message.h>
#include <google/protobuf/util/json_util.h>
#include <nlohmann/json.hpp>

#include "clients/grpc_call.h"
#include "clients/reflection/raw_call.h"
#include "gaze/v1/gaze.pb.h"

namespace gazeview {
namespace {

namespace pb = google::protobuf;

constexpr double kFindTimeoutS = 120;  // a find turns the head up to 8 times and waits for frames

}  // namespace

std::string ErrorJson(const std::string& code, const std::string& message, const std::string& reason,
                      const std::string& field) {
  const nlohmann::json error = {{"code", code}, {"message", message}, {"reason", reason}, {"field", field}};
  return nlohmann::json{{"ok", false}, {"error", error}}.dump();
}

GrpcBridge::GrpcBridge(std::shared_ptr<grpc::Channel> channel, double timeout_s)
    : channel_(std::move(channel)), timeout_s_(timeout_s) {}

HttpReply GrpcBridge::Call(const std::string& method_name, const std::string& json_request) const {
  const pb::ServiceDescriptor* service = gaze::v1::GetStatusRequest::descriptor()->file()->FindServiceByName("Gaze");
  const pb::MethodDescriptor* method = service->FindMethodByName(method_name);
  if (method == nullptr) return {404, ErrorJson("NOT_FOUND", "gaze.v1.Gaze has no method '" + method_name + "'")};
  if (method->client_streaming() || method->server_streaming()) {
    return {400, ErrorJson("INVALID_ARGUMENT", method_name + " streams; the page calls unary methods only")};
  }
  pb::MessageFactory& factory = *pb::MessageFactory::generated_factory();
  std::unique_ptr<pb::Message> request(factory.GetPrototype(method->input_type())->New());
  std::unique_ptr<pb::Message> reply(factory.GetPrototype(method->output_type())->New());
  if (const auto parsed = pb::util::JsonStringToMessage(json_request, request.get()); !parsed.ok()) {
    return {400, ErrorJson("INVALID_ARGUMENT", "the request is not a " + method->input_type()->full_name() +
                                                   " in JSON: " + std::string(parsed.message()))};
  }
  const double timeout_s = method->name() == "Find" ? kFindTimeoutS : timeout_s_;
  const auto deadline = std::chrono::system_clock::now() + std::chrono::duration_cast<std::chrono::system_clock::duration>(
                                                               std::chrono::duration<double>(timeout_s));
  std::string reply_bytes;
  const grpc::Status status = gazectl::RawCall(channel_, "/" + service->full_name() + "/" + method->name(),
                                               request->SerializeAsString(), deadline, &reply_bytes);
  if (!status.ok()) {
    const gazectl::ErrorReason why = gazectl::ReasonOf(status);
    return {200, ErrorJson(gazectl::CodeName(status.error_code()), status.error_message(), why.reason, why.field)};
  }
  if (!reply->ParseFromString(reply_bytes)) {
    return {502, ErrorJson("INTERNAL", "gazed's reply is not a " + method->output_type()->full_name())};
  }
  return {200, R"({"ok":true,"reply":)" + PageJson(*reply) + "}"};
}

std::string PageJson(const pb::Message& message) {
  pb::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  options.always_print_primitive_fields = true;
  std::string json;
  (void)pb::util::MessageToJsonString(message, &json, options);
  return json;
}

}  // namespace gazeview
