#include "clients/grpc_call.h"

#include <chrono>
#include <cstdint>
#include <cstdio>

#include <grpcpp/support/error_details.h>

#include "google/rpc/error_details.pb.h"
#include "google/rpc/status.pb.h"

namespace gazectl {
namespace {

// Whether gazed was heard from: a status code can come from gazed, or be made up by gRPC
// while it could not connect.
bool Connected(grpc::Channel& channel) { return channel.GetState(false) == GRPC_CHANNEL_READY; }

}  // namespace

const char* CodeName(grpc::StatusCode code) {
  static constexpr const char* kCodes[] = {
      "OK", "CANCELLED", "UNKNOWN", "INVALID_ARGUMENT", "DEADLINE_EXCEEDED", "NOT_FOUND",
      "ALREADY_EXISTS", "PERMISSION_DENIED", "RESOURCE_EXHAUSTED", "FAILED_PRECONDITION",
      "ABORTED", "OUT_OF_RANGE", "UNIMPLEMENTED", "INTERNAL", "UNAVAILABLE", "DATA_LOSS",
      "UNAUTHENTICATED"};
  const int number = static_cast<int>(code);
  return number >= 0 && number <= 16 ? kCodes[number] : "an unknown code";
}

ErrorReason ReasonOf(const grpc::Status& status) {
  google::rpc::Status details;
  if (status.error_details().empty() || !grpc::ExtractErrorDetails(status, &details).ok()) return {};
  for (const google::protobuf::Any& detail : details.details()) {
    google::rpc::ErrorInfo info;
    if (!detail.UnpackTo(&info)) continue;
    const auto field = info.metadata().find("field");
    return {info.reason(), field == info.metadata().end() ? "" : field->second};
  }
  return {};
}

std::shared_ptr<grpc::Channel> Connect(const Args& args) {
  return grpc::CreateChannel(args.address, grpc::InsecureChannelCredentials());
}

std::chrono::system_clock::time_point DeadlineOf(const Args& args) {
  return std::chrono::system_clock::now() + std::chrono::microseconds(static_cast<int64_t>(args.timeout_s * 1e6));
}

void SetDeadline(const Args& args, grpc::ClientContext* context) { context->set_deadline(DeadlineOf(args)); }

int ReportFailure(const Args& args, const grpc::Status& status, grpc::Channel& channel) {
  const grpc::StatusCode code = status.error_code();
  if (!Connected(channel) && (code == grpc::StatusCode::UNAVAILABLE || code == grpc::StatusCode::DEADLINE_EXCEEDED)) {
    std::fprintf(stderr,
                 "gazectl: cannot reach gazed at %s within %g s (%s): is it running? "
                 "(--address sets where to look)\n",
                 args.address.c_str(), args.timeout_s, status.error_message().c_str());
  } else if (code == grpc::StatusCode::DEADLINE_EXCEEDED) {
    std::fprintf(stderr, "gazectl: the call to gazed at %s timed out after %g s: %s (--timeout S waits longer)\n",
                 args.address.c_str(), args.timeout_s, status.error_message().c_str());
  } else {
    const ErrorReason why = ReasonOf(status);
    std::string reason;
    if (!why.reason.empty()) reason = " (" + why.reason + (why.field.empty() ? "" : ", field " + why.field) + ")";
    std::fprintf(stderr, "gazectl: gazed at %s answered %s%s: %s\n", args.address.c_str(),
                 CodeName(code), reason.c_str(),
                 status.error_message().c_str());
  }
  return 1;
}

int FinishStream(const Args& args, const grpc::Status& status, long received, long wanted, const char* what,
                 grpc::Channel& channel) {
  if (status.ok()) return 0;
  if (status.error_code() != grpc::StatusCode::DEADLINE_EXCEEDED || wanted == 0 || !Connected(channel)) {
    return ReportFailure(args, status, channel);
  }
  std::fprintf(stderr, "gazectl: only %ld of %ld %s from gazed at %s within %g s (--timeout S bounds the whole stream)\n",
               received, wanted, what, args.address.c_str(), args.timeout_s);
  return 1;
}

}  // namespace gazectl
