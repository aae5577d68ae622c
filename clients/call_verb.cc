// The call verb: any unary method of gaze.v1.Gaze by name, its request and reply as JSON,
// as grpcurl offers (it is not in Debian 12). The methods and messages are gazectl's own
// compiled-in descriptors of gaze.v1.
#include <cstdio>
#include <future>
#include <string>

#include <google/protobuf/descriptor.h>
#include <google/protobuf/dynamic_message.h>
#include <google/protobuf/util/json_util.h>
#include <grpcpp/generic/generic_stub.h>

#include "clients/grpc_call.h"
#include "clients/verbs.h"
#include "gaze/v1/gaze.grpc.pb.h"

namespace gazectl {
namespace {

namespace pb = google::protobuf;

std::string MethodNames(const pb::ServiceDescriptor& service, bool unary) {
  std::string names;
  for (int i = 0; i < service.method_count(); ++i) {
    const pb::MethodDescriptor& m = *service.method(i);
    if ((m.client_streaming() || m.server_streaming()) == !unary) names += (names.empty() ? "" : " ") + m.name();
  }
  return names;
}

}  // namespace

int RunCall(const Args& args) {
  if (args.rest.empty() || args.rest.size() > 2) {
    throw UsageError("call needs a method and its request as JSON, e.g. gazectl call GetEgomap '{}'");
  }
  const pb::ServiceDescriptor* service = pb::DescriptorPool::generated_pool()->FindServiceByName("gaze.v1.Gaze");
  const pb::MethodDescriptor* method = service->FindMethodByName(args.rest[0]);
  if (method == nullptr) throw UsageError("gaze.v1.Gaze has no method '" + args.rest[0] + "' (unary ones: " + MethodNames(*service, true) + ")");
  if (method->client_streaming() || method->server_streaming()) {
    throw UsageError(args.rest[0] + " streams: call takes the unary methods (" + MethodNames(*service, true) +
                     "); the streams have their verbs (watch, events, poke, headpose --follow)");
  }
  pb::DynamicMessageFactory factory;
  std::unique_ptr<pb::Message> request(factory.GetPrototype(method->input_type())->New());
  std::unique_ptr<pb::Message> reply(factory.GetPrototype(method->output_type())->New());
  const std::string json = args.rest.size() == 2 ? args.rest[1] : "{}";
  if (const auto parsed = pb::util::JsonStringToMessage(json, request.get()); !parsed.ok()) {
    throw UsageError("the request is not a " + method->input_type()->full_name() + " in JSON: " + std::string(parsed.message()));
  }
  std::string bytes;
  request->SerializeToString(&bytes);
  grpc::Slice slice(bytes);
  const grpc::ByteBuffer sent(&slice, 1);
  grpc::ByteBuffer received;
  const auto channel = Connect(args);
  grpc::GenericStub stub(channel);
  grpc::ClientContext context;
  SetDeadline(args, &context);
  std::promise<grpc::Status> done;
  stub.UnaryCall(&context, "/" + service->full_name() + "/" + method->name(), grpc::StubOptions(), &sent, &received,
                 [&done](grpc::Status status) { done.set_value(std::move(status)); });
  const grpc::Status status = done.get_future().get();
  if (!status.ok()) return ReportFailure(args, status, *channel);
  std::vector<grpc::Slice> slices;
  (void)received.Dump(&slices);
  std::string reply_bytes;
  for (const grpc::Slice& s : slices) reply_bytes.append(reinterpret_cast<const char*>(s.begin()), s.size());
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
