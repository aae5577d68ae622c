#pragma once

#include <grpcpp/grpcpp.h>

#include "gaze/v1/gaze.grpc.pb.h"
#include "service/behaviour/object_memory.h"
#include "service/stages/gaze_stage.h"
#include "service/stages/recognition_stage.h"

namespace gazed {

/// gaze.v1.Gaze's recognition area: the object memory listed, shown and forgotten, and
/// recognition on the latest frame. Handlers only validate, call the core and map the
/// result. Thread-safe.
class ObjectHandlers {
 public:
  /// All null without a robot; those given must outlive the handlers.
  ObjectHandlers(ObjectMemory* objects, RecognitionStage* recognition, GazeStage* gaze)
      : objects_(objects), recognition_(recognition), gaze_(gaze) {}

  grpc::Status ListObjects(const gaze::v1::ListObjectsRequest* request, gaze::v1::ListObjectsResponse* response);
  grpc::Status GetObject(const gaze::v1::GetObjectRequest* request, gaze::v1::Object* response);
  grpc::Status ForgetObject(const gaze::v1::ForgetObjectRequest* request, gaze::v1::Object* response);
  grpc::Status RecogniseOnce(const gaze::v1::RecogniseOnceRequest* request, gaze::v1::Recognition* response);

 private:
  /// The object `id` names, or INVALID_ARGUMENT / NOT_FOUND saying what to do.
  grpc::Status Find(const std::string& id, PokeStore::StoredObject* object) const;
  void ToObjectProto(const PokeStore::StoredObject& object, gaze::v1::Object* proto) const;

  ObjectMemory* objects_;
  RecognitionStage* recognition_;
  GazeStage* gaze_;
};

}  // namespace gazed
