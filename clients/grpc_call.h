#pragma once

#include <chrono>
#include <memory>
#include <string>

#include <grpcpp/grpcpp.h>

#include "clients/gazectl_args.h"

namespace gazectl {

/// What the google.rpc.ErrorInfo in a failed call's details says: a stable reason (e.g.
/// "OUT_OF_REACH") and the request field at fault; both "" when the status has none.
struct ErrorReason {
  std::string reason, field;
};
ErrorReason ReasonOf(const grpc::Status& status);

/// The canonical name of a status code ("NOT_FOUND"), or "an unknown code".
const char* CodeName(grpc::StatusCode code);

/// A channel to gazed at --address.
std::shared_ptr<grpc::Channel> Connect(const Args& args);

/// --timeout from now.
std::chrono::system_clock::time_point DeadlineOf(const Args& args);
/// The call's deadline: --timeout from now.
void SetDeadline(const Args& args, grpc::ClientContext* context);

/// Prints why a call on `channel` failed and returns 1: gazed unreachable (no connection
/// within --timeout), the call timed out (with gazed's reason when it gave one), or the
/// status gazed answered, with its ErrorInfo reason and field.
int ReportFailure(const Args& args, const grpc::Status& status, grpc::Channel& channel);

/// The end of a stream of `wanted` messages (0: until interrupted) with its deadline set
/// by SetDeadline: 0 when it ended well, else 1 after saying so; `received` of them came,
/// `what` names them (e.g. "gaze events").
int FinishStream(const Args& args, const grpc::Status& status, long received, long wanted, const char* what,
                 grpc::Channel& channel);

}  // namespace gazectl
