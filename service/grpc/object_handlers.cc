#include "service/grpc/object_handlers.h"

#include <google/protobuf/util/time_util.h>
#include <opencv2/imgproc.hpp>

#include "recognition/object_prototype.h"
#include "service/base/png.h"
#include "service/grpc/snapshot_images.h"
#include "service/grpc/status_mapping.h"

namespace gazed {
namespace {

using google::protobuf::util::TimeUtil;

const grpc::Status kNoRobot = Failure(grpc::StatusCode::FAILED_PRECONDITION,
                                      "recognition learns from pokes and needs a robot: start gazed with camera.source = sim or remote",
                                      "NO_ROBOT");

// The view cut out: its mask's box, black off the object.
void AddViewImages(const PokeRecord& view, gaze::v1::ObjectView* proto) {
  const cv::Rect box = cv::boundingRect(view.mask);
  cv::Mat object;
  view.contact_rgb(box).copyTo(object, view.mask(box));
  proto->set_poke(view.id());
  proto->set_rgb_png(EncodePng(object));
  proto->set_mask_png(EncodePng(view.mask(box).clone()));
}

}  // namespace

grpc::Status ObjectHandlers::Find(const std::string& id, PokeStore::StoredObject* object) const {
  const std::optional<int> number = ParseObjectId(id);
  if (!number) {
    return Failure(grpc::StatusCode::INVALID_ARGUMENT, "'" + id + "' is not an object id: ids are objects/<n>, e.g. objects/0",
                   "INVALID_ID", "id");
  }
  const std::optional<PokeStore::StoredObject> found = objects_->Find(*number);
  if (!found) {
    return Failure(grpc::StatusCode::NOT_FOUND, "no object " + id + " (it was forgotten or never made; gazectl objects lists them)",
                   "UNKNOWN_OBJECT", "id");
  }
  *object = *found;
  return grpc::Status::OK;
}

void ObjectHandlers::ToObjectProto(const PokeStore::StoredObject& object, gaze::v1::Object* proto) const {
  proto->set_id(ObjectId(object.id));
  for (const uint64_t poke : object.views) proto->add_views("pokes/" + std::to_string(poke));
  *proto->mutable_created() = TimeUtil::MillisecondsToTimestamp(object.created_unix_ms);
  *proto->mutable_last_seen() = *proto->mutable_created();
  const std::optional<tracking::EgomapEntry> entry = gaze_ ? gaze_->egomap().Find(ObjectId(object.id)) : std::nullopt;
  if (entry) {
    proto->set_egomap_target(entry->target);
    if (entry->seen_unix_s * 1000 > static_cast<double>(object.created_unix_ms)) {
      *proto->mutable_last_seen() = TimeUtil::MillisecondsToTimestamp(static_cast<int64_t>(entry->seen_unix_s * 1000));
    }
  }
}

grpc::Status ObjectHandlers::ListObjects(const gaze::v1::ListObjectsRequest*, gaze::v1::ListObjectsResponse* response) {
  return Guarded([&]() -> grpc::Status {
    if (objects_ == nullptr) return kNoRobot;
    for (const PokeStore::StoredObject& object : objects_->Objects()) ToObjectProto(object, response->add_objects());
    response->set_catalog(objects_->CatalogSummary());
    return grpc::Status::OK;
  });
}

grpc::Status ObjectHandlers::GetObject(const gaze::v1::GetObjectRequest* request, gaze::v1::Object* response) {
  return Guarded([&]() -> grpc::Status {
    if (objects_ == nullptr) return kNoRobot;
    PokeStore::StoredObject object;
    if (grpc::Status status = Find(request->id(), &object); !status.ok()) return status;
    ToObjectProto(object, response);
    const std::vector<PokeRecord> views = objects_->Views(object);
    if (views.empty()) return grpc::Status::OK;
    std::vector<cv::Mat> rgb, masks;
    for (const PokeRecord& view : views) {
      rgb.push_back(view.contact_rgb);
      masks.push_back(view.mask);
      AddViewImages(view, response->add_view_images());
    }
    const recognition::Prototype prototype = recognition::PrototypeOf(rgb, masks);
    response->set_average_png(EncodePng(prototype.average_rgb));
    response->set_prototype(views[prototype.best].id());
    return grpc::Status::OK;
  });
}

grpc::Status ObjectHandlers::ForgetObject(const gaze::v1::ForgetObjectRequest* request, gaze::v1::Object* response) {
  return Guarded([&]() -> grpc::Status {
    if (objects_ == nullptr) return kNoRobot;
    PokeStore::StoredObject object;
    if (grpc::Status status = Find(request->id(), &object); !status.ok()) return status;
    ToObjectProto(object, response);
    // Its egomap entry and its words go with it (ObjectMemory's on_retired).
    if (!objects_->Forget(object.id)) {
      return Failure(grpc::StatusCode::NOT_FOUND, "no object " + request->id() + " (just forgotten)", "UNKNOWN_OBJECT", "id");
    }
    return grpc::Status::OK;
  });
}

grpc::Status ObjectHandlers::RecogniseOnce(const gaze::v1::RecogniseOnceRequest*, gaze::v1::Recognition* response) {
  return Guarded([&]() -> grpc::Status {
    if (recognition_ == nullptr || gaze_ == nullptr) return kNoRobot;
    const std::optional<GazeView> view = gaze_->LatestView();
    if (!view) {
      return Failure(grpc::StatusCode::FAILED_PRECONDITION,
                     "no frame seen yet (since the start or the last sim reset): if the simulation is paused, "
                     "gazectl sim step --frames 1 takes one",
                     "NOT_READY");
    }
    const RecognitionResult result = recognition_->Recognise(Frame{view->left_rgb, view->stamp_ns, view->sequence, std::nullopt});
    *response->mutable_stamp() = TimeUtil::NanosecondsToTimestamp(result.stamp_ns);
    response->set_frame_sequence(result.sequence);
    response->set_known_objects(result.known_objects);
    response->set_recognise_ms(result.recognise_ms);
    for (const ObjectSighting& s : result.sightings) {
      gaze::v1::Sighting* proto = response->add_sightings();
      proto->set_object(ObjectId(s.object));
      proto->set_box_x(s.box.x);
      proto->set_box_y(s.box.y);
      proto->set_box_width(s.box.width);
      proto->set_box_height(s.box.height);
      proto->set_centre_u(s.centre.x);
      proto->set_centre_v(s.centre.y);
      proto->set_scale(s.scale);
      proto->set_confidence(s.confidence);
    }
    response->set_overlay_png(EncodePng(MarkSightings(view->left_rgb, result)));
    return grpc::Status::OK;
  });
}

}  // namespace gazed
