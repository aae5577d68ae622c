#pragma once

#include "gaze/v1/gaze.grpc.pb.h"
#include "status_board.h"

namespace gazed {

/// The gaze.v1.Gaze gRPC service. Handlers validate, read the core state and map the
/// result; they never touch vision state directly. Thread-safe (sync server pool).
class GazeService final : public gaze::v1::Gaze::Service {
 public:
  /// `board` must outlive the service.
  explicit GazeService(const StatusBoard& board) : board_(board) {}

  grpc::Status GetStatus(grpc::ServerContext* context, const gaze::v1::GetStatusRequest* request,
                         gaze::v1::Status* response) override;

 private:
  const StatusBoard& board_;
};

/// Fills a gaze.v1.Status from a snapshot of the board.
void ToStatusProto(const StatusSnapshot& snapshot, gaze::v1::Status* status);

}  // namespace gazed
