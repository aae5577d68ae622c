#pragma once

#include <string>

#include "gaze/v1/gaze.grpc.pb.h"
#include "service/stages/head_pose_stage.h"

namespace gazed {

/// gaze.v1.Gaze's head-pose area: flat-track's estimates, latest or streamed. Thread-safe.
class HeadPoseHandlers {
 public:
  /// `head_pose` (null when flat-track does not run) must outlive the handlers.
  explicit HeadPoseHandlers(const HeadPoseStage* head_pose) : head_pose_(head_pose) {}

  grpc::Status GetHeadPose(const gaze::v1::GetHeadPoseRequest* request, gaze::v1::HeadPose* response);
  grpc::Status StreamHeadPose(grpc::ServerContext* context, const gaze::v1::StreamHeadPoseRequest* request,
                              grpc::ServerWriter<gaze::v1::HeadPose>* writer);

 private:
  /// The head-pose stage for `camera` ("" is flat-track's own), or NOT_FOUND.
  grpc::Status Find(const std::string& camera, const HeadPoseStage** stage) const;

  const HeadPoseStage* head_pose_;
};

}  // namespace gazed
