#include "service/grpc/naming_handlers.h"

#include <google/protobuf/util/time_util.h>

#include "common/units.h"
#include "service/grpc/call_deadline.h"
#include "service/grpc/gaze_state_proto.h"
#include "service/grpc/status_mapping.h"

namespace gazed {
namespace {

using google::protobuf::util::TimeUtil;

constexpr auto kDefaultFindDeadline = std::chrono::seconds(30);

const grpc::Status kNoRobot = Failure(grpc::StatusCode::FAILED_PRECONDITION,
                                      "naming is of things the robot has poked and needs a robot: start gazed with "
                                      "camera.source = sim or remote",
                                      "NO_ROBOT");

void ToWordProto(const WordEntry& e, gaze::v1::Word* out) {
  out->set_word(e.word);
  out->set_target(e.holder);
  out->set_namings(e.namings);
  out->set_namings_needed(e.needed);
  out->set_firm(e.firm());
  *out->mutable_first_named() = TimeUtil::MillisecondsToTimestamp(e.first_unix_ms);
  *out->mutable_last_named() = TimeUtil::MillisecondsToTimestamp(e.last_unix_ms);
}

NamingMode ModeOf(gaze::v1::NamingMode mode) {
  switch (mode) {
    case gaze::v1::MOVE: return NamingMode::kMove;
    case gaze::v1::CORRECT: return NamingMode::kCorrect;
    default: return NamingMode::kHear;
  }
}

}  // namespace

grpc::Status NamingHandlers::KnownHolder(const std::string& id, const std::string& field) const {
  if (id == "person") return grpc::Status::OK;
  const std::optional<int> number = ParseObjectId(id);
  if (!number) {
    return Failure(grpc::StatusCode::INVALID_ARGUMENT,
                   "'" + id + "' is not a thing to name: objects/<n> (gazectl objects lists them) or person", "INVALID_ID",
                   field);
  }
  if (!objects_->Find(*number)) {
    return Failure(grpc::StatusCode::NOT_FOUND, "no object " + id + " (it was forgotten or never made; gazectl objects lists them)",
                   "UNKNOWN_OBJECT", field);
  }
  return grpc::Status::OK;
}

grpc::Status NamingHandlers::HolderOf(const gaze::v1::NameRequest& request, std::string* holder) const {
  using gaze::v1::NameRequest;
  if (request.target_case() == NameRequest::kObject) {
    *holder = request.object();
    return KnownHolder(*holder, "object");
  }
  if (request.target_case() == NameRequest::kEgomapTarget) {
    const std::optional<tracking::EgomapEntry> entry = gaze_->egomap().Find(request.egomap_target());
    if (!entry) {
      return Failure(grpc::StatusCode::NOT_FOUND, "no egomap entry '" + request.egomap_target() + "' (gazectl egomap lists them)",
                     "UNKNOWN_TARGET", "egomap_target");
    }
    if (tracking::Egomap::IsAnonymous(entry->target)) {
      return Failure(grpc::StatusCode::FAILED_PRECONDITION,
                     entry->target + " is a fixation on nothing the robot knows as an object: poke it first (gazectl poke "
                                     "--egomap " + entry->target + "), then name it",
                     "NOT_AN_OBJECT", "egomap_target");
    }
    *holder = entry->target;
    return KnownHolder(*holder, "egomap_target");
  }
  // What the robot fixates: the tracker's target while it follows one, else what lies on the
  // left eye's optical axis (after a look at a direction or a place).
  const GazeSnapshot now = gaze_->Snapshot();
  const bool follows = !now.target.empty() && tracking::FollowsTarget(now.tracker_state);
  *holder = follows ? now.target : "";
  if (holder->empty() || tracking::Egomap::IsAnonymous(*holder)) {
    const std::optional<GazeView> view = gaze_->LatestView();
    if (view) {
      // The fixation is a region, not a pixel: a click or a look at a direction leaves the
      // object near it, and its recognised regions need not cover its middle.
      const cv::Point fovea(view->left_rgb.cols / 2, view->left_rgb.rows / 2);
      *holder = recognition_->ObjectAt(view->left_rgb, follows ? cv::Point(now.target_px) : fovea, view->left_rgb.cols / 20);
    }
    if (holder->empty() && follows) {
      return Failure(grpc::StatusCode::FAILED_PRECONDITION,
                     "the robot fixates " + now.target + ", which is not an object it knows: poke it (gazectl poke --egomap " +
                         now.target + ") so it can learn it, then name it",
                     "NOT_AN_OBJECT");
    }
    if (holder->empty()) {
      return Failure(grpc::StatusCode::FAILED_PRECONDITION,
                     "the robot fixates nothing it knows as an object: look at the thing first (gazectl look), poke it if "
                     "it is new (gazectl poke), or name an object by its id (gazectl name WORD --object objects/<n>)",
                     "NOTHING_FIXATED");
    }
  }
  return KnownHolder(*holder, "");
}

grpc::Status NamingHandlers::Name(const gaze::v1::NameRequest* request, gaze::v1::Word* response) {
  return Guarded([&]() -> grpc::Status {
    if (lexicon_ == nullptr) return kNoRobot;
    Lexicon::Normalise(request->word());  // a malformed word is refused before anything else is asked
    std::string holder;
    if (grpc::Status status = HolderOf(*request, &holder); !status.ok()) return status;
    const Naming naming = lexicon_->Name(request->word(), holder, ModeOf(request->mode()));
    ToWordProto(naming.entry, response);
    response->set_change(naming.change);
    response->set_previous_target(naming.previous_holder);
    return grpc::Status::OK;
  });
}

grpc::Status NamingHandlers::ForgetWord(const gaze::v1::ForgetWordRequest* request, gaze::v1::Word* response) {
  return Guarded([&]() -> grpc::Status {
    if (lexicon_ == nullptr) return kNoRobot;
    ToWordProto(lexicon_->Forget(request->word()), response);
    return grpc::Status::OK;
  });
}

grpc::Status NamingHandlers::ListWords(const gaze::v1::ListWordsRequest* request, gaze::v1::ListWordsResponse* response) {
  return Guarded([&]() -> grpc::Status {
    if (lexicon_ == nullptr) return kNoRobot;
    if (!request->target().empty() && request->target() != "person" && !ParseObjectId(request->target())) {
      return Failure(grpc::StatusCode::INVALID_ARGUMENT, "'" + request->target() + "' is not objects/<n> or person",
                     "INVALID_ID", "target");
    }
    for (const WordEntry& e : lexicon_->Words(request->target())) ToWordProto(e, response->add_words());
    return grpc::Status::OK;
  });
}

grpc::ServerUnaryReactor* NamingHandlers::Find(grpc::CallbackServerContext* context, const gaze::v1::FindRequest* request,
                                               gaze::v1::FindResult* response) {
  grpc::ServerUnaryReactor* reactor = context->DefaultReactor();
  const grpc::Status refused = Guarded([&]() -> grpc::Status {
    if (find_ == nullptr) return kNoRobot;
    find_->Find(request->word(), WorkDeadline(*context, kDefaultFindDeadline), [context] { return context->IsCancelled(); },
                [reactor, response](const FindBehaviour::Result& result) {
                  const auto* found = std::get_if<Found>(&result);
                  if (found == nullptr) {
                    reactor->Finish(Guarded([&]() -> grpc::Status { throw std::get<FindError>(result); }));
                    return;
                  }
                  response->set_word(found->word);
                  response->set_target(found->target);
                  response->set_found_by(found->by == FoundBy::kLastPlace ? gaze::v1::LAST_PLACE : gaze::v1::SEARCHED_NEARBY);
                  response->set_azimuth_deg(Deg(found->direction.azimuth_rad));
                  response->set_elevation_deg(Deg(found->direction.elevation_rad));
                  response->set_distance_m(found->distance_m);
                  response->set_u(found->pixel.x);
                  response->set_v(found->pixel.y);
                  response->set_confidence(found->confidence);
                  response->set_looks(found->looks);
                  response->set_robot_s(found->robot_s);
                  response->set_wall_ms(found->wall_ms);
                  ToGazeStateProto(found->gaze, response->mutable_gaze());
                  reactor->Finish(grpc::Status::OK);
                });
    return grpc::Status::OK;
  });
  if (!refused.ok()) reactor->Finish(refused);
  return reactor;
}

}  // namespace gazed
