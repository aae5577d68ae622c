#pragma once

#include <grpcpp/grpcpp.h>

#include "gaze/v1/gaze.grpc.pb.h"
#include "service/base/event_log.h"

namespace gazed {

/// gaze.v1.Gaze's one result stream (Subscribe): the service's events, filtered by kind
/// and object, resumed after a sequence number while the log still holds it. Thread-safe.
class EventHandlers {
 public:
  /// `log` (null: no stream) must outlive the handlers.
  explicit EventHandlers(const EventLog* log) : log_(log) {}

  grpc::Status Subscribe(grpc::ServerContext* context, const gaze::v1::SubscribeRequest* request,
                         grpc::ServerWriter<gaze::v1::Event>* writer);

 private:
  const EventLog* log_;
};

/// True if `kind` ("gaze.saccade_onset") is one of `wanted`, as itself or its area ("gaze");
/// none wanted: all are.
bool KindWanted(const std::string& kind, const google::protobuf::RepeatedPtrField<std::string>& wanted);

}  // namespace gazed
