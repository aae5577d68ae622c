#pragma once

#include "gaze/v1/gaze.grpc.pb.h"
#include "service/base/status_board.h"
#include "service/behaviour/look_behaviour.h"
#include "service/robot/robot.h"
#include "service/stages/gaze_stage.h"
#include "service/stages/head_pose_stage.h"

namespace gazed {

/// The gaze.v1.Gaze gRPC service. Handlers validate, call a core and map the result; no
/// exception escapes one (every one becomes a canonical status, status_mapping.h). Short
/// calls run on the sync server pool; LookAt is a callback method that holds no thread
/// while the head moves. Thread-safe.
class GazeService final : public gaze::v1::Gaze::WithCallbackMethod_LookAt<gaze::v1::Gaze::Service> {
 public:
  /// `board`, `sim` (null when the robot is not simulated), `head_pose` (null when
  /// flat-track does not run), `gaze` and `look` (null without a robot) must outlive the service.
  GazeService(const StatusBoard& board, SimClock* sim, const HeadPoseStage* head_pose, GazeStage* gaze,
              LookBehaviour* look)
      : board_(board), sim_(sim), head_pose_(head_pose), gaze_(gaze), look_(look) {}

  grpc::Status GetStatus(grpc::ServerContext* context, const gaze::v1::GetStatusRequest* request,
                         gaze::v1::Status* response) override;
  grpc::Status GetSimClock(grpc::ServerContext* context, const gaze::v1::GetSimClockRequest* request,
                           gaze::v1::SimClock* response) override;
  grpc::Status PauseSim(grpc::ServerContext* context, const gaze::v1::PauseSimRequest* request,
                        gaze::v1::SimClock* response) override;
  grpc::Status ResumeSim(grpc::ServerContext* context, const gaze::v1::ResumeSimRequest* request,
                         gaze::v1::SimClock* response) override;
  grpc::Status StepSim(grpc::ServerContext* context, const gaze::v1::StepSimRequest* request,
                       gaze::v1::SimClock* response) override;
  grpc::Status ResetSim(grpc::ServerContext* context, const gaze::v1::ResetSimRequest* request,
                        gaze::v1::SimClock* response) override;
  grpc::Status GetHeadPose(grpc::ServerContext* context, const gaze::v1::GetHeadPoseRequest* request,
                           gaze::v1::HeadPose* response) override;
  grpc::Status StreamHeadPose(grpc::ServerContext* context, const gaze::v1::StreamHeadPoseRequest* request,
                              grpc::ServerWriter<gaze::v1::HeadPose>* writer) override;
  using WithCallbackMethod_LookAt::LookAt;  // the sync one it replaces, hidden otherwise
  grpc::ServerUnaryReactor* LookAt(grpc::CallbackServerContext* context, const gaze::v1::LookAtRequest* request,
                                   gaze::v1::GazeState* response) override;
  grpc::Status StreamGazeEvents(grpc::ServerContext* context, const gaze::v1::StreamGazeEventsRequest* request,
                                grpc::ServerWriter<gaze::v1::GazeEvent>* writer) override;
  grpc::Status GetGazeState(grpc::ServerContext* context, const gaze::v1::GetGazeStateRequest* request,
                            gaze::v1::GazeState* response) override;
  grpc::Status GetEgomap(grpc::ServerContext* context, const gaze::v1::GetEgomapRequest* request,
                         gaze::v1::Egomap* response) override;
  grpc::Status SetGazeParams(grpc::ServerContext* context, const gaze::v1::GazeParams* request,
                             gaze::v1::GazeParams* response) override;
  grpc::Status GetSnapshot(grpc::ServerContext* context, const gaze::v1::GetSnapshotRequest* request,
                           gaze::v1::Snapshot* response) override;

 private:
  /// The head-pose stage for `camera` ("" is flat-track's own), or NOT_FOUND.
  grpc::Status FindHeadPose(const std::string& camera, const HeadPoseStage** stage) const;
  /// Runs `action` on the sim and maps its errors to status codes.
  grpc::Status WithSim(const std::function<SimClockReport(SimClock&)>& action,
                       gaze::v1::SimClock* response);

  const StatusBoard& board_;
  SimClock* sim_;
  const HeadPoseStage* head_pose_;
  GazeStage* gaze_;
  LookBehaviour* look_;
};

/// Fills a gaze.v1.Status from a snapshot of the board.
void ToStatusProto(const StatusSnapshot& snapshot, gaze::v1::Status* status);

}  // namespace gazed
