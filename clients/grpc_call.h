#pragma once

#include <memory>

#include <grpcpp/grpcpp.h>

#include "gazectl_args.h"

namespace gazectl {

/// A channel to gazed at --address.
std::shared_ptr<grpc::Channel> Connect(const Args& args);
/// The call's deadline: --timeout from now.
void SetDeadline(const Args& args, grpc::ClientContext* context);
/// Prints why a call failed (unreachable, or the status gazed answered) and returns 1.
int ReportFailure(const Args& args, const grpc::Status& status);

}  // namespace gazectl
