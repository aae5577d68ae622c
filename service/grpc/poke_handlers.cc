#include "service/grpc/poke_handlers.h"

#include <chrono>


#include "segmentation/poke_strip.h"
#include "service/base/png.h"
#include "service/grpc/look_target_proto.h"
#include "service/grpc/status_mapping.h"

namespace gazed {
namespace {

constexpr int kDefaultPageSize = 50, kMaxPageSize = 1000;
constexpr double kMaxWatchS = 600;

const grpc::Status kNoRobot = Failure(grpc::StatusCode::FAILED_PRECONDITION,
                                      "poking needs a robot: start gazed with camera.source = sim or remote", "NO_ROBOT");

gaze::v1::PokeAction ActionProto(PokeAction action) {
  return static_cast<gaze::v1::PokeAction>(static_cast<int>(action) + 1);
}

gaze::v1::PokeStage StageProto(PokeStage stage) {
  switch (stage) {
    case PokeStage::kFixating: return gaze::v1::FIXATING;
    case PokeStage::kReaching: return gaze::v1::REACHING;
    case PokeStage::kWatching: return gaze::v1::WATCHING;
    case PokeStage::kContact: return gaze::v1::CONTACT;
    case PokeStage::kSegmenting: return gaze::v1::SEGMENTING;
    case PokeStage::kDone: return gaze::v1::DONE;
    case PokeStage::kFailed: return gaze::v1::FAILED;
    case PokeStage::kCancelled: return gaze::v1::CANCELLED;
  }
  return gaze::v1::POKE_STAGE_UNSPECIFIED;
}

// The poke named `id`, or NOT_FOUND / INVALID_ARGUMENT saying what an id looks like.
grpc::Status Number(const std::string& id, uint64_t* number) {
  const std::optional<uint64_t> parsed = ParsePokeId(id);
  if (!parsed) {
    return Failure(grpc::StatusCode::INVALID_ARGUMENT, "'" + id + "' is not a poke id: ids are pokes/<n>, e.g. pokes/1",
                   "INVALID_ID", "id");
  }
  *number = *parsed;
  return grpc::Status::OK;
}

grpc::Status NotFound(const std::string& id) {
  return Failure(grpc::StatusCode::NOT_FOUND, "no poke " + id + " (gazectl pokes lists them)", "UNKNOWN_POKE", "id");
}

}  // namespace

void ToPokeOperation(const PokeRecord& r, bool with_images, gaze::v1::PokeOperation* op) {
  op->set_id(r.id());
  op->set_stage(StageProto(r.stage));
  op->set_done(IsFinal(r.stage));
  op->set_message(r.message);
  op->set_action(ActionProto(r.action));
  op->set_who(r.who);
  op->set_started_s(r.started_s);
  op->set_finished_s(r.finished_s);
  op->mutable_created()->set_seconds(r.created_unix_ms / 1000);
  op->mutable_created()->set_nanos(static_cast<int32_t>(r.created_unix_ms % 1000) * 1000000);
  if (r.stage != PokeStage::kDone && r.contact_rgb.empty()) return;
  gaze::v1::PokeResult* result = op->mutable_result();  // a refused cut keeps its frames
  result->set_target_x(r.target_Torso.x());
  result->set_target_y(r.target_Torso.y());
  result->set_target_z(r.target_Torso.z());
  result->set_arm(r.arm);
  result->set_contact_s(r.contact_s);
  result->set_box_x(r.features.box.x);
  result->set_box_y(r.features.box.y);
  result->set_box_width(r.features.box.width);
  result->set_box_height(r.features.box.height);
  result->set_area_px(r.features.area_px);
  for (double hu : r.features.hu) result->add_hu_moments(hu);
  for (float bin : r.features.histogram) result->add_colour_histogram(bin);
  result->set_segment_ms(r.segment_ms);
  result->set_cycle_s(r.cycle_s);
  if (!with_images) return;
  result->set_mask_png(EncodePng(r.mask));
  result->set_manipulator_mask_png(EncodePng(r.manipulator_mask));
  result->set_before_png(EncodePng(r.before_rgb));
  result->set_contact_png(EncodePng(r.contact_rgb));
  result->set_evidence_png(EncodePng(r.evidence));
  if (!r.contact_rgb.empty() && !r.evidence.empty()) {
    result->set_strip_png(EncodePng(segmentation::DrawPokeStrip(r.contact_rgb, r.evidence == 255, r.evidence == 128, r.mask)));
  }
}

grpc::Status PokeHandlers::Poke(const gaze::v1::PokeRequest* request, gaze::v1::PokeOperation* response) {
  return Guarded([&]() -> grpc::Status {
    if (poke_ == nullptr) return kNoRobot;
    const std::optional<LookTarget> target = LookTargetOf(*request);
    if (!target) {
      return Failure(grpc::StatusCode::INVALID_ARGUMENT, "Poke needs a target: pixel, direction or egomap_target", "NO_TARGET",
                     "target");
    }
    const int action = request->action();
    if (action < 0 || action > gaze::v1::WATCH) {
      return Failure(grpc::StatusCode::INVALID_ARGUMENT,
                     "unknown action " + std::to_string(action) + ": SIDE_TAP, BACK_SLAP, PULL_IN, PUSH_AWAY or WATCH",
                     "INVALID_ACTION", "action");
    }
    const PokeAction chosen = action == 0 ? PokeAction::kSideTap : static_cast<PokeAction>(action - 1);
    const double watch_s = request->watch_s();
    if (!(watch_s >= 0 && watch_s <= kMaxWatchS)) {  // NaN too
      return Failure(grpc::StatusCode::INVALID_ARGUMENT,
                     "watch_s " + std::to_string(watch_s) + " is outside [0, " + std::to_string(static_cast<int>(kMaxWatchS)) +
                         "] s",
                     "INVALID_WATCH", "watch_s");
    }
    if (watch_s > 0 && chosen != PokeAction::kWatch) {
      return Failure(grpc::StatusCode::INVALID_ARGUMENT, "watch_s goes with action WATCH", "INVALID_WATCH", "watch_s");
    }
    ToPokeOperation(poke_->Start(*target, chosen, watch_s), false, response);
    return grpc::Status::OK;
  });
}

grpc::Status PokeHandlers::GetPoke(const gaze::v1::GetPokeRequest* request, gaze::v1::PokeOperation* response) {
  return Guarded([&]() -> grpc::Status {
    if (poke_ == nullptr) return kNoRobot;
    uint64_t number = 0;
    if (grpc::Status bad = Number(request->id(), &number); !bad.ok()) return bad;
    const std::optional<PokeRecord> record = poke_->Get(number);
    if (!record) return NotFound(request->id());
    ToPokeOperation(*record, true, response);
    return grpc::Status::OK;
  });
}

grpc::Status PokeHandlers::ListPokes(const gaze::v1::ListPokesRequest* request, gaze::v1::ListPokesResponse* response) {
  return Guarded([&]() -> grpc::Status {
    if (poke_ == nullptr) return kNoRobot;
    const int size = request->page_size() == 0 ? kDefaultPageSize : request->page_size();
    if (size < 0 || size > kMaxPageSize) {
      return Failure(grpc::StatusCode::INVALID_ARGUMENT,
                     "page_size " + std::to_string(request->page_size()) + " is outside [0, " + std::to_string(kMaxPageSize) + "]",
                     "INVALID_PAGE", "page_size");
    }
    uint64_t before = 0;
    if (!request->page_token().empty()) {
      const std::optional<uint64_t> token = ParsePokeId(request->page_token());
      if (!token) {
        return Failure(grpc::StatusCode::INVALID_ARGUMENT, "page_token '" + request->page_token() + "' is not one ListPokes gave",
                       "INVALID_PAGE", "page_token");
      }
      before = *token;
    }
    const std::vector<PokeRecord> records = poke_->List(before, size + 1);  // one more: is there a next page?
    for (size_t i = 0; i < records.size() && static_cast<int>(i) < size; ++i) {
      ToPokeOperation(records[i], false, response->add_pokes());
    }
    if (static_cast<int>(records.size()) > size) response->set_next_page_token(records[static_cast<size_t>(size) - 1].id());
    return grpc::Status::OK;
  });
}

grpc::Status PokeHandlers::CancelPoke(const gaze::v1::CancelPokeRequest* request, gaze::v1::PokeOperation* response) {
  return Guarded([&]() -> grpc::Status {
    if (poke_ == nullptr) return kNoRobot;
    uint64_t number = 0;
    if (grpc::Status bad = Number(request->id(), &number); !bad.ok()) return bad;
    const std::optional<PokeRecord> record = poke_->Cancel(number);
    if (!record) return NotFound(request->id());
    ToPokeOperation(*record, false, response);
    return grpc::Status::OK;
  });
}

grpc::Status PokeHandlers::WatchPoke(grpc::ServerContext* context, const gaze::v1::WatchPokeRequest* request,
                                     grpc::ServerWriter<gaze::v1::PokeOperation>* writer) {
  return Guarded([&]() -> grpc::Status {
    if (poke_ == nullptr) return kNoRobot;
    uint64_t number = 0;
    if (grpc::Status bad = Number(request->id(), &number); !bad.ok()) return bad;
    uint64_t version = 0;
    while (!context->IsCancelled()) {
      const uint64_t seen = version;
      const std::optional<PokeRecord> record =
          poke_->WaitChange(number, &version, std::chrono::steady_clock::now() + std::chrono::milliseconds(200));
      if (!record) return NotFound(request->id());
      if (version == seen && !IsFinal(record->stage)) continue;  // nothing new yet: check for a cancelled call
      gaze::v1::PokeOperation operation;
      ToPokeOperation(*record, IsFinal(record->stage), &operation);
      if (!writer->Write(operation)) return grpc::Status::OK;  // the client went away
      if (IsFinal(record->stage)) return grpc::Status::OK;
    }
    return grpc::Status::OK;
  });
}

}  // namespace gazed
