#include "service/grpc/grpc_server.h"

#include <stdexcept>

#include <grpc/support/log.h>
#include <grpcpp/ext/proto_server_reflection_plugin.h>
#include <grpcpp/health_check_service_interface.h>
#include <grpcpp/security/server_credentials.h>
#include <grpcpp/server_builder.h>

#include "service/base/log.h"

namespace gazed {
namespace {

// gRPC core's own lines (e.g. a multi-line dump for a busy port, which gazed says in one
// line of its own) go to gazed's log at debug level: shown only with log.level = debug.
void ForwardGrpcLog(gpr_log_func_args* args) {
  GAZED_LOG(Debug) << "grpc " << gpr_log_severity_string(args->severity) << " " << args->file << ":" << args->line
                   << ": " << args->message;
}

}  // namespace

GrpcServer::GrpcServer(const std::string& address,
                       const std::vector<ServedService>& services) {
  gpr_set_log_function(ForwardGrpcLog);
  grpc::EnableDefaultHealthCheckService(true);
  grpc::reflection::InitProtoReflectionServerBuilderPlugin();
  grpc::ServerBuilder builder;
  // gRPC sets SO_REUSEPORT by default, which lets a second gazed bind a port in use and
  // steal half its calls: turn it off so a busy port is an error.
  builder.AddChannelArgument(GRPC_ARG_ALLOW_REUSEPORT, 0);
  builder.AddListeningPort(address, grpc::InsecureServerCredentials(), &port_);
  for (const auto& served : services) builder.RegisterService(served.service);
  server_ = builder.BuildAndStart();
  if (server_ == nullptr || port_ == 0) {
    if (server_ != nullptr) server_->Shutdown();
    throw std::runtime_error("cannot listen on " + address +
                             ": the port is in use or the address is not on this host "
                             "(choose another with --grpc-address HOST:PORT)");
  }
  auto* health = server_->GetHealthCheckService();
  health->SetServingStatus(true);
  for (const auto& served : services) health->SetServingStatus(served.name, true);
}

GrpcServer::~GrpcServer() { Shutdown(std::chrono::system_clock::now()); }

void GrpcServer::Shutdown(std::chrono::system_clock::time_point deadline) {
  if (server_ == nullptr) return;
  server_->GetHealthCheckService()->SetServingStatus(false);
  server_->Shutdown(deadline);
  server_->Wait();
  server_.reset();
}

}  // namespace gazed
