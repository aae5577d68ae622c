// gaze.v1.Gaze's head-pose calls: flat-track's estimates, latest or streamed.
#include <google/protobuf/util/time_util.h>

#include "service/grpc/head_pose_handlers.h"
#include "service/grpc/poll_stream.h"
#include "service/grpc/status_mapping.h"

namespace gazed {
namespace {

void ToHeadPoseProto(const std::string& camera, const HeadPoseSample& sample, gaze::v1::HeadPose* out) {
  const headpose::HeadPoseEstimate& e = sample.estimate;
  out->set_camera(camera);
  *out->mutable_stamp() = google::protobuf::util::TimeUtil::NanosecondsToTimestamp(sample.stamp_ns);
  out->set_frame_sequence(sample.frame_sequence);
  out->set_tracked(e.tracked);
  out->set_oriented(e.oriented);
  out->set_reinitialised(e.reinitialised);
  out->set_held(e.held);
  gaze::v1::FlatTrackCoordinates* c = out->mutable_flat_track();
  c->set_x(e.coords.x), c->set_y(e.coords.y), c->set_z(e.coords.z);
  c->set_theta(e.coords.theta), c->set_sx(e.coords.sx), c->set_sy(e.coords.sy);
  out->set_yaw_deg(e.euler.yaw);
  out->set_pitch_deg(e.euler.pitch);
  out->set_roll_deg(e.euler.roll);
  out->set_x(e.position.x());
  out->set_y(e.position.y());
  out->set_z(e.position.z());
  out->set_confidence(e.confidence);
}

}  // namespace

grpc::Status HeadPoseHandlers::Find(const std::string& camera, const HeadPoseStage** stage) const {
  if (head_pose_ == nullptr)
    return Failure(grpc::StatusCode::NOT_FOUND, "flat-track runs on no camera (headpose.camera = none)", "NO_HEAD_POSE");
  if (!camera.empty() && camera != head_pose_->camera())
    return Failure(grpc::StatusCode::NOT_FOUND, "flat-track does not run on camera '" + camera + "'; it runs on '" +
                                                     head_pose_->camera() + "' (headpose.camera sets it)",
                     "UNKNOWN_CAMERA", "camera");
  *stage = head_pose_;
  return grpc::Status::OK;
}

grpc::Status HeadPoseHandlers::GetHeadPose(const gaze::v1::GetHeadPoseRequest* request, gaze::v1::HeadPose* response) {
  return Guarded([&]() -> grpc::Status {
    const HeadPoseStage* stage = nullptr;
    if (grpc::Status found = Find(request->camera(), &stage); !found.ok()) return found;
    const std::optional<HeadPoseSample> sample = stage->Latest();
    if (!sample)
      return Failure(grpc::StatusCode::UNAVAILABLE, "no frame from '" + stage->camera() + "' has reached flat-track yet",
                     "NOT_READY");
    ToHeadPoseProto(stage->camera(), *sample, response);
    return grpc::Status::OK;
  });
}

grpc::Status HeadPoseHandlers::StreamHeadPose(grpc::ServerContext* context, const gaze::v1::StreamHeadPoseRequest* request,
                                         grpc::ServerWriter<gaze::v1::HeadPose>* writer) {
  return Guarded([&]() -> grpc::Status {
    const HeadPoseStage* stage = nullptr;
    if (grpc::Status found = Find(request->camera(), &stage); !found.ok()) return found;
    uint64_t last = stage->Latest() ? stage->Latest()->count : 0;
    return PollStream(context, writer, request->max_poses(),
                      [&](std::chrono::steady_clock::time_point deadline) -> std::optional<gaze::v1::HeadPose> {
                        const auto sample = stage->WaitNewer(last, deadline);
                        if (!sample) return std::nullopt;
                        last = sample->count;
                        gaze::v1::HeadPose pose;
                        ToHeadPoseProto(stage->camera(), *sample, &pose);
                        return pose;
                      });
  });
}

}  // namespace gazed
