#include "service/app/gazed_app.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "service/base/log.h"
#include "service/dds/topics.h"
#include "service/robot/dds_robot.h"
#include "service/robot/sim_robot.h"
#include "service/stages/camera_pinhole.h"

namespace gazed {

std::vector<GazedApp::Camera> GazedApp::MakeCameras(const Config& config) {
  std::vector<Camera> cameras;
  if (config.camera.source == CameraSource::kSim) {
    robot_ = std::make_unique<SimRobot>(config.sim, config.camera);
  } else if (config.camera.source == CameraSource::kRemote) {
    robot_ = std::make_unique<DdsRobot>(*dds_, 10.0, cv::Size(config.camera.width, config.camera.height));
  } else {
    cameras.push_back({config.camera.name, CreateFrameSource(config.camera)});
    return cameras;
  }
  cameras.push_back({"left_eye", robot_->EyeSource(sim::Eye::kLeft)});
  cameras.push_back({"right_eye", robot_->EyeSource(sim::Eye::kRight)});
  return cameras;
}

void GazedApp::MakeHeadPose(const Config& config, const std::vector<Camera>& cameras) {
  if (config.headpose_camera == "none") return;
  const std::string name = config.headpose_camera.empty() ? cameras.front().name : config.headpose_camera;
  const auto camera = std::find_if(cameras.begin(), cameras.end(), [&](const Camera& c) { return c.name == name; });
  if (camera == cameras.end()) {
    std::string names;
    for (const Camera& c : cameras) names += (names.empty() ? "" : ", ") + c.name;
    throw ConfigError("headpose.camera: '" + name + "' is not a camera (cameras: " + names + "; or none)");
  }
  const tracking::Pinhole model = PinholeOf(config.camera, camera->source->size());
  head_pose_ = std::make_unique<HeadPoseStage>(*dds_, name, config.headpose_tracker, model);
  board_->SetModule("headpose", ModuleState::kRunning, config.headpose_tracker + " on " + name + " (focal length " +
                                                           std::to_string(static_cast<int>(model.fx)) + " px)");
}

namespace {

/// `path`, or `file` under the XDG state directory (created if need be).
std::string StatePath(const std::string& path, const std::string& file) {
  if (!path.empty()) return path;
  const char* state = std::getenv("XDG_STATE_HOME");
  const char* home = std::getenv("HOME");
  const std::filesystem::path dir = state ? std::filesystem::path(state) / "gazed"
                                          : std::filesystem::path(home ? home : ".") / ".local/state/gazed";
  std::error_code error;
  std::filesystem::create_directories(dir, error);  // a failure shows when the file is opened
  return (dir / file).string();
}

}  // namespace

void GazedApp::MakeGaze(const Config& config) {
  if (robot_ == nullptr) return;
  const tracking::Pinhole camera = PinholeOf(config.camera, cv::Size(config.camera.width, config.camera.height));
  try {
    const bool in_step = config.camera.source == CameraSource::kSim && config.sim.mode != SimMode::kRealtime;
    recognition_ = std::make_unique<RecognitionStage>(*dds_, OpticalFrameId("left_eye"));
    RecognitionStage* recognition = recognition_.get();
    gaze_ = std::make_unique<GazeStage>(
        *robot_, *dds_,
        GazeStage::Options{camera, StatePath(config.egomap_path, "egomap.sqlite"), in_step,
                           [recognition, events = events_.get()](const cv::Mat& rgb, cv::Point px) {
                             std::string id = recognition->ObjectAt(rgb, px);
                             if (!id.empty()) events->Post({0, 0, 0, "egomap.filed", id, "a fixation recognised", {}});
                             return id;
                           },
                           [recognition](const cv::Mat& rgb, const std::string& id) -> std::optional<cv::Point> {
                             const std::optional<ObjectSighting> seen = recognition->Locate(rgb, id);
                             if (!seen) return std::nullopt;
                             return cv::Point(seen->centre);
                           }});
  } catch (const tracking::EgomapError& error) {
    throw ConfigError(std::string("egomap.path: ") + error.what());
  }
  arbiter_ = std::make_unique<Arbiter>();
  look_ = std::make_unique<LookBehaviour>(*gaze_, *arbiter_);
  board_->SetModule("gaze", ModuleState::kRunning, "attention, tracker and gaze control on both eyes; egomap " +
                                                       gaze_->egomap().path());
}

void GazedApp::MakePoke(const Config& config) {
  if (robot_ == nullptr) return;
  const bool in_step = config.camera.source == CameraSource::kSim && config.sim.mode != SimMode::kRealtime;
  segmentation_ = std::make_unique<SegmentationStage>(segmentation::PokeWatchOptions{}, in_step);
  try {
    poke_store_ = std::make_unique<PokeStore>(StatePath(config.pokes_path, "pokes.sqlite"));
  } catch (const PokeStoreError& error) {
    throw ConfigError(std::string("pokes.path: ") + error.what());
  }
  PokeBehaviour::Options options;
  options.camera = PinholeOf(config.camera, cv::Size(config.camera.width, config.camera.height));
  options.idle_every_s = config.poke_idle_every_s;
  poke_publisher_ = std::make_unique<PokePublisher>(*dds_, OpticalFrameId("left_eye"));
  try {
    catalog_ = std::make_unique<CatalogLearning>(*poke_store_);
    word_store_ = std::make_unique<WordStore>(poke_store_->path());
    lexicon_ = std::make_unique<Lexicon>(*word_store_, [events = events_.get()](const std::string& change, const WordEntry& w) {
      events->Post({0, 0, 0, "naming." + change, w.holder, "'" + w.word + "'",
                    {{"namings", w.namings}, {"namings_needed", w.needed}, {"firm", w.firm()}}});
    });
    objects_ = std::make_unique<ObjectMemory>(
        *poke_store_, *catalog_, [stage = recognition_.get()](auto known) { stage->SetKnown(std::move(known)); },
        [this](int gone, std::optional<int> into) {
          try {  // its egomap entry goes; its words go too, or move with its views
            if (gaze_->RemoveEgomapEntry(ObjectId(gone))) {
              events_->Post({0, 0, 0, "egomap.removed", ObjectId(gone), into ? "its views are another's" : "forgotten", {}});
            }
            if (into) lexicon_->MoveHolder(ObjectId(gone), ObjectId(*into));
            if (!into) lexicon_->DropHolder(ObjectId(gone));
          } catch (const std::exception& error) {
            GAZED_LOG(Warn) << ObjectId(gone) << " is gone, but its egomap entry or words are not: " << error.what();
          }
        });
    // A kill between an object going and its words and egomap entry following it left them
    // naming it: they follow it now.
    std::vector<int> held;
    for (const WordEntry& w : lexicon_->Words()) {
      if (const std::optional<int> id = ParseObjectId(w.holder)) held.push_back(*id);
    }
    for (const tracking::EgomapEntry& e : gaze_->egomap().entries()) {
      if (const std::optional<int> id = ParseObjectId(e.target)) held.push_back(*id);
    }
    std::sort(held.begin(), held.end());
    held.erase(std::unique(held.begin(), held.end()), held.end());
    objects_->Reconcile(held);
  } catch (const PokeStoreError& error) {
    throw ConfigError(std::string("pokes.path: ") + error.what());
  }
  find_ = std::make_unique<FindBehaviour>(
      *lexicon_, *look_, *arbiter_, *gaze_,
      [recognition = recognition_.get()](const cv::Mat& rgb, const std::string& id) { return recognition->Locate(rgb, id); },
      [this](const std::string& id) -> std::optional<Eigen::Vector3d> {
        const std::optional<int> number = ParseObjectId(id);
        const std::optional<PokeStore::StoredObject> object = number ? objects_->Find(*number) : std::nullopt;
        if (!object || object->views.empty()) return std::nullopt;
        const std::optional<PokeRecord> poke = poke_store_->Get(object->views.back(), false);
        if (!poke) return std::nullopt;
        return poke->target_Torso;
      },
      [events = events_.get(), lexicon = lexicon_.get()](const std::string& word, const FindBehaviour::Result& result) {
        if (const auto* found = std::get_if<Found>(&result)) {
          events->Post({0, 0, found->gaze.time_s, "find.found", found->target, "'" + word + "' " + FoundByName(found->by),
                        {{"looks", found->looks}, {"robot_s", found->robot_s}, {"confidence", found->confidence}}});
          return;
        }
        std::string holder;  // what the word names, so a client watching one object sees its finds end
        try {
          if (const std::optional<WordEntry> named = lexicon->Find(word)) holder = named->holder;
        } catch (const NamingError&) {  // a malformed word: the find ended naming nothing
        }
        events->Post({0, 0, 0, "find.ended", holder, "'" + word + "': " + std::get<FindError>(result).what(), {}});
      });
  const auto recognition_line = [this] {
    return objects_->Summary() + "; orientation catalog learned from the pokes: " + catalog_->Summary();
  };
  poke_ = std::make_unique<PokeBehaviour>(
      *robot_, *gaze_, *segmentation_, *arbiter_, *poke_store_, options,
      [this, publisher = poke_publisher_.get(), recognition_line](const PokeRecord& r) {
        if (!publisher->Publish(r)) {
          GAZED_LOG(Warn) << r.id() << ": DDS refused its segmentation record";
        }
        events_->Post({0, 0, r.finished_s, std::string("segmentation.") + PokeStageName(r.stage), r.id(), r.message,
                       {{"area_px", r.features.area_px}, {"box_x", r.features.box.x}, {"box_y", r.features.box.y},
                        {"box_width", r.features.box.width}, {"box_height", r.features.box.height}}});
        catalog_->Learn(r);
        if (const std::optional<int> object = objects_->Enrol(r)) {
          events_->Post({0, 0, r.finished_s, "recognition.enrolled", ObjectId(*object), "a view: " + r.id(), {}});
        }
        board_->SetModule("recognition", ModuleState::kRunning, recognition_line());
      },
      [this](const PokeRecord& r) {
        events_->Post({0, 0, robot_->State().time_s, std::string("segmentation.") + PokeStageName(r.stage), r.id(),
                       r.message, {}});
      });
  board_->SetModule("segmentation", ModuleState::kRunning,
                    "active segmentation by poking on the left eye; pokes " + poke_store_->path());
  board_->SetModule("recognition", ModuleState::kRunning, recognition_line());
}

GazedApp::GazedApp(const Config& config) {
  events_ = std::make_unique<EventLog>(config.events_replay);
  dds_ = std::make_unique<DdsParticipant>(config.dds);
  GAZED_LOG(Info) << "DDS: " << dds_->transport_summary();
  std::vector<Camera> cameras = MakeCameras(config);
  std::vector<CameraReport> reports;
  for (const Camera& camera : cameras) {
    const cv::Size size = camera.source->size();
    reports.push_back({camera.source->description(), size.width, size.height, config.camera.rate_hz,
                       ImageTopic(camera.name), OpticalFrameId(camera.name)});
  }
  board_ = std::make_unique<StatusBoard>(reports, config.dds.domain,
                                         robot_ != nullptr ? robot_->description() : "none");
  board_->SetModule("dds", ModuleState::kRunning, dds_->transport_summary());

  heartbeat_ = std::make_unique<HeartbeatPublisher>(*dds_, *board_, config.status_rate_hz);
  MakeHeadPose(config, cameras);
  MakeGaze(config);
  MakePoke(config);
  event_relay_ = std::make_unique<EventRelay>(*events_, gaze_ ? &gaze_->events() : nullptr, head_pose_.get());
  if (recognition_ != nullptr) {
    recognition_->set_on_result([relay = event_relay_.get()](const RecognitionResult& r) { relay->OnRecognition(r); });
  }
  for (size_t i = 0; i < cameras.size(); ++i) {
    auto publisher = std::make_unique<FramePublisher>(*dds_, ImageTopic(cameras[i].name),
                                                      OpticalFrameId(cameras[i].name),
                                                      PoseTopic(cameras[i].name));
    FramePublisher* sink = publisher.get();
    frame_publishers_.push_back(std::move(publisher));
    std::vector<FrameLoop::Sink> sinks{[sink](const Frame& frame) { sink->Publish(frame); }};
    if (head_pose_ != nullptr && head_pose_->camera() == cameras[i].name) {
      sinks.push_back([stage = head_pose_.get()](const Frame& frame) { stage->OnFrame(frame); });
    }
    if (gaze_ != nullptr) {
      const sim::Eye eye = cameras[i].name == "left_eye" ? sim::Eye::kLeft : sim::Eye::kRight;
      sinks.push_back([stage = gaze_.get(), eye](const Frame& frame) { stage->OnEyeFrame(eye, frame); });
      if (eye == sim::Eye::kLeft) {
        sinks.push_back([stage = segmentation_.get()](const Frame& frame) { stage->OnFrame(frame); });
        sinks.push_back([stage = recognition_.get()](const Frame& frame) { stage->OnFrame(frame); });
      }
    }
    frame_loops_.push_back(std::make_unique<FrameLoop>(cameras[i].name, i, std::move(cameras[i].source),
                                                       *board_, std::move(sinks)));
  }

  gaze_service_ = std::make_unique<GazeService>(GazeService::Cores{
      *board_, robot_ != nullptr ? robot_->sim_clock() : nullptr, head_pose_.get(), gaze_.get(), look_.get(), poke_.get(),
      objects_.get(), recognition_.get(), lexicon_.get(), find_.get(), events_.get()});
  grpc_server_ = std::make_unique<GrpcServer>(
      config.grpc_address, std::vector<ServedService>{{"gaze.v1.Gaze", gaze_service_.get()}});
  board_->SetModule("grpc", ModuleState::kRunning, config.grpc_address);
  GAZED_LOG(Info) << "gRPC: gaze.v1.Gaze, health and reflection on " << config.grpc_address;

  for (auto& loop : frame_loops_) loop->Start();
  for (const CameraReport& report : reports) {
    GAZED_LOG(Info) << "camera: " << report.source << " " << report.width << "x" << report.height
                    << " at " << config.camera.rate_hz << " Hz on " << report.topic;
  }
}

GazedApp::~GazedApp() { Shutdown(); }

void GazedApp::Shutdown() {
  if (grpc_server_ == nullptr) return;  // already shut down
  if (find_ != nullptr) find_->Stop();  // the server waits for the replies of calls in flight
  if (look_ != nullptr) look_->Stop();
  if (poke_ != nullptr) poke_->Stop();
  // Calls in flight get this long to finish; an idle client connection also holds the
  // server until the deadline, so it bounds every shutdown.
  grpc_server_->Shutdown(std::chrono::system_clock::now() + std::chrono::milliseconds(250));
  grpc_server_.reset();
  GAZED_LOG(Debug) << "gRPC stopped";
  event_relay_->Stop();  // it reads the gaze's and flat-track's events, which go below
  // The poke in flight retracts its arm and ends while frames still flow: a sim in step
  // waits for its frames to be taken.
  poke_.reset();
  poke_publisher_.reset();
  find_.reset();
  objects_.reset();
  lexicon_.reset();
  word_store_.reset();
  catalog_.reset();
  poke_store_.reset();
  frame_loops_.clear();
  segmentation_.reset();
  GAZED_LOG(Debug) << "frame loops stopped";
  look_.reset();  // ends the looks on their way
  if (gaze_ != nullptr) robot_->SetHeadControl({});  // no tick runs after: its counters can be read
  if (gaze_ != nullptr) {
    const LockWaitMeter& locks = gaze_->control_waits();
    GAZED_LOG(Info) << "control tick: " << locks.tries() << " tries of a lock, the longest " << locks.longest_ms()
                    << " ms, " << locks.slow() << " over 0.1 ms; it never waits: " << locks.deferred()
                    << " found the lock held and handed over a tick later, as did " << gaze_->control_deferred()
                    << " exchanges with perception";
  }
  gaze_.reset();  // takes its controller off the robot
  recognition_.reset();  // after the gaze, which asks it what a fixation is on
  event_relay_.reset();  // after recognition, which tells it what it sees
  arbiter_.reset();
  heartbeat_.reset();
  frame_publishers_.clear();
  head_pose_.reset();
  robot_.reset();
  dds_.reset();
  GAZED_LOG(Debug) << "left the DDS domain";
}

}  // namespace gazed
