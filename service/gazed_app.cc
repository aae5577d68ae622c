#include "gazed_app.h"

#include <chrono>

#include "log.h"
#include "topics.h"

namespace gazed {

GazedApp::GazedApp(const Config& config) {
  std::unique_ptr<FrameSource> source = CreateFrameSource(config);
  const cv::Size size = source->size();
  board_ = std::make_unique<StatusBoard>(
      CameraReport{source->description(), size.width, size.height, config.camera_rate_hz,
                   ImageTopic(config.camera_name), OpticalFrameId(config.camera_name)},
      config.dds_domain);

  dds_ = std::make_unique<DdsParticipant>(
      DdsOptions{config.dds_domain, config.dds_interface, config.dds_peers,
                 config.dds_shared_memory, config.dds_shm_segment_mib, "gazed"});
  board_->SetModule("dds", ModuleState::kRunning, dds_->transport_summary());
  GAZED_LOG(Info) << "DDS: " << dds_->transport_summary();

  frame_publisher_ = std::make_unique<FramePublisher>(*dds_, config.camera_name);
  heartbeat_ = std::make_unique<HeartbeatPublisher>(*dds_, *board_, config.status_rate_hz);
  frame_loop_ = std::make_unique<FrameLoop>(
      std::move(source), *board_,
      std::vector<FrameLoop::Sink>{[this](const Frame& frame) { frame_publisher_->Publish(frame); }});

  gaze_service_ = std::make_unique<GazeService>(*board_);
  grpc_server_ = std::make_unique<GrpcServer>(
      config.grpc_address, std::vector<ServedService>{{"gaze.v1.Gaze", gaze_service_.get()}});
  board_->SetModule("grpc", ModuleState::kRunning, config.grpc_address);
  GAZED_LOG(Info) << "gRPC: gaze.v1.Gaze, health and reflection on " << config.grpc_address;

  frame_loop_->Start();
  GAZED_LOG(Info) << "camera: " << board_->Snapshot().camera.source << " " << size.width << "x"
                  << size.height << " at " << config.camera_rate_hz << " Hz on "
                  << ImageTopic(config.camera_name);
}

GazedApp::~GazedApp() { Shutdown(); }

void GazedApp::Shutdown() {
  if (grpc_server_ == nullptr) return;  // already shut down
  // Calls in flight get this long to finish; an idle client connection also holds the
  // server until the deadline, so it bounds every shutdown.
  grpc_server_->Shutdown(std::chrono::system_clock::now() + std::chrono::milliseconds(250));
  grpc_server_.reset();
  GAZED_LOG(Debug) << "gRPC stopped";
  frame_loop_.reset();
  GAZED_LOG(Debug) << "frame loop stopped";
  heartbeat_.reset();
  frame_publisher_.reset();
  dds_.reset();
  GAZED_LOG(Debug) << "left the DDS domain";
}

}  // namespace gazed
