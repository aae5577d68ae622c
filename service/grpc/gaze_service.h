#pragma once

#include "gaze/v1/gaze.grpc.pb.h"
#include "service/base/status_board.h"
#include "service/grpc/event_handlers.h"
#include "service/grpc/gaze_handlers.h"
#include "service/grpc/head_pose_handlers.h"
#include "service/grpc/naming_handlers.h"
#include "service/grpc/object_handlers.h"
#include "service/grpc/poke_handlers.h"
#include "service/grpc/sim_handlers.h"
#include "service/robot/robot.h"
#include "service/stages/gaze_stage.h"
#include "service/stages/head_pose_stage.h"

namespace gazed {

/// The gaze.v1.Gaze gRPC service: one handler class per area (status here, the sim clock,
/// head pose, gaze, poking, recognition, naming) behind the one service, each call
/// forwarded to its area. Handlers validate, call a core and map the result; no exception
/// escapes one (status_mapping.h). Short calls run on the sync server pool; LookAt and
/// Find are callback methods that hold no thread while the head moves. Thread-safe.
class GazeService final
    : public gaze::v1::Gaze::WithCallbackMethod_LookAt<gaze::v1::Gaze::WithCallbackMethod_Find<gaze::v1::Gaze::Service>> {
 public:
  /// The cores behind the service; each must outlive it.
  struct Cores {
    const StatusBoard& board;
    SimClock* sim = nullptr;                  ///< null when the robot is not simulated
    const HeadPoseStage* head_pose = nullptr;  ///< null when flat-track does not run
    GazeStage* gaze = nullptr;                ///< these null without a robot
    LookBehaviour* look = nullptr;
    PokeBehaviour* poke = nullptr;
    ObjectMemory* objects = nullptr;
    RecognitionStage* recognition = nullptr;
    Lexicon* lexicon = nullptr;
    FindBehaviour* find = nullptr;
    const EventLog* events = nullptr;         ///< null: no Subscribe
  };
  explicit GazeService(const Cores& c)
      : board_(c.board), sim_(c.sim, c.gaze), head_pose_(c.head_pose), gaze_(c.gaze, c.look), poke_(c.poke),
        objects_(c.objects, c.recognition, c.gaze), naming_(c.lexicon, c.find, c.objects, c.gaze, c.recognition),
        events_(c.events) {}

  grpc::Status GetStatus(grpc::ServerContext* context, const gaze::v1::GetStatusRequest* request,
                         gaze::v1::Status* response) override;

  grpc::Status GetSimClock(grpc::ServerContext*, const gaze::v1::GetSimClockRequest*, gaze::v1::SimClock* response) override {
    return sim_.GetSimClock(response);
  }
  grpc::Status PauseSim(grpc::ServerContext*, const gaze::v1::PauseSimRequest*, gaze::v1::SimClock* response) override {
    return sim_.PauseSim(response);
  }
  grpc::Status ResumeSim(grpc::ServerContext*, const gaze::v1::ResumeSimRequest*, gaze::v1::SimClock* response) override {
    return sim_.ResumeSim(response);
  }
  grpc::Status StepSim(grpc::ServerContext*, const gaze::v1::StepSimRequest* request, gaze::v1::SimClock* response) override {
    return sim_.StepSim(request, response);
  }
  grpc::Status ResetSim(grpc::ServerContext*, const gaze::v1::ResetSimRequest*, gaze::v1::SimClock* response) override {
    return sim_.ResetSim(response);
  }
  grpc::Status PersonPoke(grpc::ServerContext*, const gaze::v1::PersonPokeRequest* request,
                          gaze::v1::SimClock* response) override {
    return sim_.PersonPoke(request, response);
  }
  grpc::Status PlaceSimObject(grpc::ServerContext*, const gaze::v1::PlaceSimObjectRequest* request,
                              gaze::v1::SimClock* response) override {
    return sim_.PlaceSimObject(request, response);
  }

  grpc::Status GetHeadPose(grpc::ServerContext*, const gaze::v1::GetHeadPoseRequest* request,
                           gaze::v1::HeadPose* response) override {
    return head_pose_.GetHeadPose(request, response);
  }
  grpc::Status StreamHeadPose(grpc::ServerContext* context, const gaze::v1::StreamHeadPoseRequest* request,
                              grpc::ServerWriter<gaze::v1::HeadPose>* writer) override {
    return head_pose_.StreamHeadPose(context, request, writer);
  }

  using WithCallbackMethod_LookAt::LookAt;  // the sync one it replaces, hidden otherwise
  grpc::ServerUnaryReactor* LookAt(grpc::CallbackServerContext* context, const gaze::v1::LookAtRequest* request,
                                   gaze::v1::GazeState* response) override {
    return gaze_.LookAt(context, request, response);
  }
  grpc::Status StreamGazeEvents(grpc::ServerContext* context, const gaze::v1::StreamGazeEventsRequest* request,
                                grpc::ServerWriter<gaze::v1::GazeEvent>* writer) override {
    return gaze_.StreamGazeEvents(context, request, writer);
  }
  grpc::Status GetGazeState(grpc::ServerContext*, const gaze::v1::GetGazeStateRequest* request,
                            gaze::v1::GazeState* response) override {
    return gaze_.GetGazeState(request, response);
  }
  grpc::Status GetEgomap(grpc::ServerContext*, const gaze::v1::GetEgomapRequest* request,
                         gaze::v1::Egomap* response) override {
    return gaze_.GetEgomap(request, response);
  }
  grpc::Status SetGazeParams(grpc::ServerContext*, const gaze::v1::GazeParams* request,
                             gaze::v1::GazeParams* response) override {
    return gaze_.SetGazeParams(request, response);
  }
  grpc::Status GetSnapshot(grpc::ServerContext*, const gaze::v1::GetSnapshotRequest* request,
                           gaze::v1::Snapshot* response) override {
    return gaze_.GetSnapshot(request, response);
  }

  grpc::Status Poke(grpc::ServerContext*, const gaze::v1::PokeRequest* request, gaze::v1::PokeOperation* response) override {
    return poke_.Poke(request, response);
  }
  grpc::Status GetPoke(grpc::ServerContext*, const gaze::v1::GetPokeRequest* request,
                       gaze::v1::PokeOperation* response) override {
    return poke_.GetPoke(request, response);
  }
  grpc::Status ListPokes(grpc::ServerContext*, const gaze::v1::ListPokesRequest* request,
                         gaze::v1::ListPokesResponse* response) override {
    return poke_.ListPokes(request, response);
  }
  grpc::Status CancelPoke(grpc::ServerContext*, const gaze::v1::CancelPokeRequest* request,
                          gaze::v1::PokeOperation* response) override {
    return poke_.CancelPoke(request, response);
  }
  grpc::Status WatchPoke(grpc::ServerContext* context, const gaze::v1::WatchPokeRequest* request,
                         grpc::ServerWriter<gaze::v1::PokeOperation>* writer) override {
    return poke_.WatchPoke(context, request, writer);
  }

  grpc::Status ListObjects(grpc::ServerContext*, const gaze::v1::ListObjectsRequest* request,
                           gaze::v1::ListObjectsResponse* response) override {
    return objects_.ListObjects(request, response);
  }
  grpc::Status GetObject(grpc::ServerContext*, const gaze::v1::GetObjectRequest* request,
                         gaze::v1::Object* response) override {
    return objects_.GetObject(request, response);
  }
  grpc::Status ForgetObject(grpc::ServerContext*, const gaze::v1::ForgetObjectRequest* request,
                            gaze::v1::Object* response) override {
    return objects_.ForgetObject(request, response);
  }
  grpc::Status RecogniseOnce(grpc::ServerContext*, const gaze::v1::RecogniseOnceRequest* request,
                             gaze::v1::Recognition* response) override {
    return objects_.RecogniseOnce(request, response);
  }

  grpc::Status Name(grpc::ServerContext*, const gaze::v1::NameRequest* request, gaze::v1::Word* response) override {
    return naming_.Name(request, response);
  }
  grpc::Status ForgetWord(grpc::ServerContext*, const gaze::v1::ForgetWordRequest* request,
                          gaze::v1::Word* response) override {
    return naming_.ForgetWord(request, response);
  }
  grpc::Status ListWords(grpc::ServerContext*, const gaze::v1::ListWordsRequest* request,
                         gaze::v1::ListWordsResponse* response) override {
    return naming_.ListWords(request, response);
  }
  using WithCallbackMethod_Find::Find;  // the sync one it replaces, hidden otherwise
  grpc::ServerUnaryReactor* Find(grpc::CallbackServerContext* context, const gaze::v1::FindRequest* request,
                                 gaze::v1::FindResult* response) override {
    return naming_.Find(context, request, response);
  }

  grpc::Status Subscribe(grpc::ServerContext* context, const gaze::v1::SubscribeRequest* request,
                         grpc::ServerWriter<gaze::v1::Event>* writer) override {
    return events_.Subscribe(context, request, writer);
  }

 private:
  const StatusBoard& board_;
  SimHandlers sim_;
  HeadPoseHandlers head_pose_;
  GazeHandlers gaze_;
  PokeHandlers poke_;
  ObjectHandlers objects_;
  NamingHandlers naming_;
  EventHandlers events_;
};

/// Fills a gaze.v1.Status from a snapshot of the board.
void ToStatusProto(const StatusSnapshot& snapshot, gaze::v1::Status* status);

}  // namespace gazed
