#pragma once

#include "gaze/v1/gaze.grpc.pb.h"
#include "service/behaviour/look_behaviour.h"
#include "service/stages/gaze_stage.h"

namespace gazed {

/// gaze.v1.Gaze's gaze area: LookAt (a callback: no thread waits while the head moves),
/// the event stream, the gaze state, the egomap, the controller's run-time settings and
/// the snapshot of what the gaze sees. Thread-safe.
class GazeHandlers {
 public:
  /// `gaze` and `look` (both null without a robot) must outlive the handlers.
  GazeHandlers(GazeStage* gaze, LookBehaviour* look) : gaze_(gaze), look_(look) {}

  grpc::ServerUnaryReactor* LookAt(grpc::CallbackServerContext* context, const gaze::v1::LookAtRequest* request,
                                   gaze::v1::GazeState* response);
  grpc::Status StreamGazeEvents(grpc::ServerContext* context, const gaze::v1::StreamGazeEventsRequest* request,
                                grpc::ServerWriter<gaze::v1::GazeEvent>* writer);
  grpc::Status GetGazeState(const gaze::v1::GetGazeStateRequest* request, gaze::v1::GazeState* response);
  grpc::Status GetEgomap(const gaze::v1::GetEgomapRequest* request, gaze::v1::Egomap* response);
  grpc::Status SetGazeParams(const gaze::v1::GazeParams* request, gaze::v1::GazeParams* response);
  grpc::Status GetSnapshot(const gaze::v1::GetSnapshotRequest* request, gaze::v1::Snapshot* response);

 private:
  GazeStage* gaze_;
  LookBehaviour* look_;
};

}  // namespace gazed
