#pragma once

#include <chrono>
#include <memory>
#include <string>
#include <vector>

#include <grpcpp/server.h>

namespace grpc {
class Service;
}

namespace gazed {

/// A service to serve and the name health checks know it by ("gaze.v1.Gaze").
struct ServedService {
  std::string name;
  grpc::Service* service;
};

/// gazed's gRPC server: the given services plus the standard health service (overall and
/// per service) and server reflection, so grpcurl and grpc_health_probe work as they do
/// against any gRPC server.
class GrpcServer {
 public:
  /// Binds `address` (HOST:PORT) and starts serving `services`, which must outlive it.
  /// @throws std::runtime_error if the address cannot be bound (in use, not permitted).
  GrpcServer(const std::string& address, const std::vector<ServedService>& services);
  ~GrpcServer();

  /// The bound port (the one gRPC chose if `address` asked for port 0).
  int port() const { return port_; }

  /// Marks every service NOT_SERVING, then stops, letting calls in flight finish until
  /// `deadline`. Idempotent.
  void Shutdown(std::chrono::system_clock::time_point deadline);

 private:
  int port_ = 0;
  std::unique_ptr<grpc::Server> server_;
};

}  // namespace gazed
