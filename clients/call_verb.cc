// The call verb: any unary method by name, its request and reply as JSON, as grpcurl
// offers (it is not in Debian 12). The methods and messages come from the server itself,
// through gRPC server reflection, so gazectl calls what a newer gazed serves too.
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include <google/protobuf/descriptor.h>
#include <google/protobuf/dynamic_message.h>
#include <google/protobuf/util/json_util.h>

#include "clients/grpc_call.h"
#include "clients/reflection/raw_call.h"
#include "clients/reflection/server_reflection.h"
#include "clients/verbs.h"

namespace gazectl {
namespace {

namespace pb = google::protobuf;

constexpr char kGaze[] = "gaze.v1.Gaze";

std::string MethodNames(const pb::ServiceDescriptor& service, bool unary) {
  std::string names;
  for (int i = 0; i < service.method_count(); ++i) {
    const pb::MethodDescriptor& m = *service.method(i);
    if ((m.client_streaming() || m.server_streaming()) == !unary) names += (names.empty() ? "" : " ") + m.name();
  }
  return names;
}

// "Method" (of gaze.v1.Gaze), "package.Service/Method" or "package.Service.Method".
std::pair<std::string, std::string> ServiceAndMethod(const std::string& spec) {
  const size_t cut = spec.find('/') != std::string::npos ? spec.rfind('/') : spec.rfind('.');
  if (cut == std::string::npos) return {kGaze, spec};
  return {spec.substr(0, cut), spec.substr(cut + 1)};
}

std::string Joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

}  // namespace

int RunCall(const Args& args) {
  if (args.rest.empty() || args.rest.size() > 2) {
    throw UsageError("call needs a method and its request as JSON, e.g. gazectl call GetEgomap '{}'");
  }
  const auto [service_name, method_name] = ServiceAndMethod(args.rest[0]);
  const auto channel = Connect(args);
  const auto deadline = DeadlineOf(args);
  ServerReflection reflection(channel, deadline);
  if (const grpc::Status loaded = reflection.Load(service_name); !loaded.ok()) {
    if (loaded.error_code() == grpc::StatusCode::UNIMPLEMENTED) {
      std::fprintf(stderr, "gazectl: the server at %s does not serve reflection, which call needs to know its methods\n",
                   args.address.c_str());
      return 1;
    }
    std::vector<std::string> services;
    if (loaded.error_code() != grpc::StatusCode::NOT_FOUND || !reflection.ListServices(&services).ok()) {
      return ReportFailure(args, loaded, *channel);
    }
    if (std::find(services.begin(), services.end(), service_name) != services.end()) {
      std::fprintf(stderr, "gazectl: the server at %s serves %s but does not describe it by reflection\n",
                   args.address.c_str(), service_name.c_str());
      return 1;
    }
    throw UsageError("the server has no service '" + service_name + "' (it serves " + Joined(services) + ")");
  }
  const pb::ServiceDescriptor* service = reflection.pool().FindServiceByName(service_name);
  if (service == nullptr) throw UsageError("'" + service_name + "' is not a service");
  const pb::MethodDescriptor* method = service->FindMethodByName(method_name);
  if (method == nullptr) {
    throw UsageError(service_name + " has no method '" + method_name + "' (unary ones: " + MethodNames(*service, true) + ")");
  }
  if (method->client_streaming() || method->server_streaming()) {
    throw UsageError(method_name + " streams: call takes the unary methods (" + MethodNames(*service, true) +
                     "); gaze.v1's streams have their verbs (watch, events, poke, headpose --follow)");
  }
  pb::DynamicMessageFactory factory(&reflection.pool());
  std::unique_ptr<pb::Message> request(factory.GetPrototype(method->input_type())->New());
  std::unique_ptr<pb::Message> reply(factory.GetPrototype(method->output_type())->New());
  const std::string json = args.rest.size() == 2 ? args.rest[1] : "{}";
  if (const auto parsed = pb::util::JsonStringToMessage(json, request.get()); !parsed.ok()) {
    throw UsageError("the request is not a " + method->input_type()->full_name() + " in JSON: " + std::string(parsed.message()));
  }
  std::string reply_bytes;
  const grpc::Status status = RawCall(channel, "/" + service->full_name() + "/" + method->name(),
                                      request->SerializeAsString(), deadline, &reply_bytes);
  if (!status.ok()) return ReportFailure(args, status, *channel);
  if (!reply->ParseFromString(reply_bytes)) {
    std::fprintf(stderr, "gazectl: the reply is not a %s\n", method->output_type()->full_name().c_str());
    return 1;
  }
  pb::util::JsonPrintOptions options;
  options.add_whitespace = true;
  options.preserve_proto_field_names = true;
  std::string out;
  (void)pb::util::MessageToJsonString(*reply, &out, options);
  std::printf("%s", out.c_str());
  return 0;
}

}  // namespace gazectl
