#pragma once

#include <memory>

#include "service/app/config.h"
#include "service/app/event_relay.h"
#include "service/base/status_board.h"
#include "service/camera/frame_loop.h"
#include "service/dds/dds_participant.h"
#include "service/dds/publishers.h"
#include "service/grpc/gaze_service.h"
#include "service/grpc/grpc_server.h"
#include "service/robot/robot.h"
#include "service/behaviour/catalog_learning.h"
#include "service/behaviour/find_behaviour.h"
#include "service/behaviour/lexicon.h"
#include "service/behaviour/object_memory.h"
#include "service/behaviour/poke_behaviour.h"
#include "service/behaviour/poke_publisher.h"
#include "service/stages/gaze_stage.h"
#include "service/stages/recognition_stage.h"
#include "service/stages/segmentation_stage.h"
#include "service/stages/head_pose_stage.h"

namespace gazed {

/// The whole service wired together from a Config: frame source and loop, DDS participant
/// and publishers, gRPC server. Construction starts everything; Shutdown() or the
/// destructor stops it in reverse order.
class GazedApp {
 public:
  /// @throws ConfigError for a source that cannot start (e.g. unreadable video) and
  ///         std::runtime_error for a port or DDS failure; nothing is left running.
  explicit GazedApp(const Config& config);
  ~GazedApp();
  GazedApp(const GazedApp&) = delete;
  GazedApp& operator=(const GazedApp&) = delete;

  /// Stops accepting calls, drains the frame loop and leaves the DDS domain. Idempotent.
  void Shutdown();

  const StatusBoard& board() const { return *board_; }

 private:
  /// A camera: its name (topic rt/gazed/<name>/image_raw) and where its frames come from.
  struct Camera {
    std::string name;
    std::unique_ptr<FrameSource> source;
  };
  std::vector<Camera> MakeCameras(const Config& config);
  /// flat-track on the camera headpose.camera names, or none. @throws ConfigError for a
  /// name that is not a camera.
  void MakeHeadPose(const Config& config, const std::vector<Camera>& cameras);
  /// The gaze on a robot's eyes, its egomap at egomap.path, and recognition on the left
  /// eye, which names its fixations. @throws ConfigError for an egomap file that cannot be used.
  void MakeGaze(const Config& config);
  /// Active segmentation and poking on a robot, finished pokes at pokes.path, the object
  /// memory and orientation catalog they teach, and the words for them and find by name. @throws
  /// ConfigError for a poke store that cannot be used.
  void MakePoke(const Config& config);

  std::unique_ptr<EventLog> events_;  // first made, last gone: every part posts to it
  std::unique_ptr<DdsParticipant> dds_;
  std::unique_ptr<Robot> robot_;  // if camera.source = sim (in-process) or remote (DDS)
  std::unique_ptr<StatusBoard> board_;
  std::vector<std::unique_ptr<FramePublisher>> frame_publishers_;
  std::unique_ptr<HeartbeatPublisher> heartbeat_;
  std::vector<std::unique_ptr<FrameLoop>> frame_loops_;
  std::unique_ptr<HeadPoseStage> head_pose_;
  std::unique_ptr<RecognitionStage> recognition_;  // with a robot; before the gaze, which asks it
  std::unique_ptr<GazeStage> gaze_;  // with a robot
  std::unique_ptr<Arbiter> arbiter_;
  std::unique_ptr<LookBehaviour> look_;
  std::unique_ptr<SegmentationStage> segmentation_;  // with a robot
  std::unique_ptr<PokeStore> poke_store_;
  std::unique_ptr<PokePublisher> poke_publisher_;
  std::unique_ptr<CatalogLearning> catalog_;
  std::unique_ptr<WordStore> word_store_;
  std::unique_ptr<Lexicon> lexicon_;  // before the object memory, which tells it of objects gone
  std::unique_ptr<ObjectMemory> objects_;
  std::unique_ptr<FindBehaviour> find_;
  std::unique_ptr<PokeBehaviour> poke_;
  std::unique_ptr<EventRelay> event_relay_;
  std::unique_ptr<GazeService> gaze_service_;
  std::unique_ptr<GrpcServer> grpc_server_;
};

}  // namespace gazed
