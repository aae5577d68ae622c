#include "service/grpc/event_handlers.h"

#include <algorithm>

#include <google/protobuf/util/time_util.h>

#include "service/grpc/poll_stream.h"
#include "service/grpc/status_mapping.h"

namespace gazed {

bool KindWanted(const std::string& kind, const google::protobuf::RepeatedPtrField<std::string>& wanted) {
  if (wanted.empty()) return true;
  const std::string area = kind.substr(0, kind.find('.'));
  return std::any_of(wanted.begin(), wanted.end(), [&](const std::string& w) { return w == kind || w == area; });
}

grpc::Status EventHandlers::Subscribe(grpc::ServerContext* context, const gaze::v1::SubscribeRequest* request,
                                      grpc::ServerWriter<gaze::v1::Event>* writer) {
  return Guarded([&]() -> grpc::Status {
    if (log_ == nullptr) return Failure(grpc::StatusCode::FAILED_PRECONDITION, "no event stream in this gazed", "NO_EVENTS");
    const std::string resync = ": resync (GetEgomap, ListObjects, ListWords) and subscribe from now (after_sequence 0)";
    uint64_t after = log_->latest();
    if (request->after_sequence() > 0) {
      if (!request->incarnation().empty() && request->incarnation() != log_->incarnation()) {
        return Failure(grpc::StatusCode::OUT_OF_RANGE,
                       "gazed has restarted since sequence " + std::to_string(request->after_sequence()) + " (incarnation " +
                           request->incarnation() + ", now " + log_->incarnation() + ")" + resync,
                       "RESTARTED", "incarnation");
      }
      if (request->after_sequence() > after) {
        return Failure(grpc::StatusCode::OUT_OF_RANGE,
                       "sequence " + std::to_string(request->after_sequence()) + " has not been given yet (the last is " +
                           std::to_string(after) + "): is it from another gazed?" + resync,
                       "SEQUENCE_AHEAD", "after_sequence");
      }
      if (request->after_sequence() + 1 < log_->oldest()) {
        return Failure(grpc::StatusCode::OUT_OF_RANGE,
                "events after " + std::to_string(request->after_sequence()) + " are no longer held (the buffer keeps the last " +
                    std::to_string(log_->capacity()) + "; the oldest now is " + std::to_string(log_->oldest()) + ")" + resync,
                       "EVICTED", "after_sequence");
      }
      after = request->after_sequence();
    }
    return PollStream(context, writer, request->max_events(),
                      [&](std::chrono::steady_clock::time_point deadline) -> std::optional<gaze::v1::Event> {
                        for (;;) {
                          const std::optional<ServiceEvent> e = log_->WaitAfter(after, deadline);
                          if (!e) return std::nullopt;
                          after = e->sequence;  // a jump past after + 1: events that fell out of the buffer
                          if (!KindWanted(e->kind, request->kinds())) continue;
                          if (!request->object().empty() && e->object != request->object()) continue;
                          gaze::v1::Event out;
                          out.set_sequence(e->sequence);
                          out.set_incarnation(log_->incarnation());
                          *out.mutable_stamp() = google::protobuf::util::TimeUtil::NanosecondsToTimestamp(e->unix_ns);
                          out.set_time_s(e->time_s);
                          out.set_kind(e->kind);
                          out.set_object(e->object);
                          out.set_detail(e->detail);
                          for (const auto& [name, value] : e->values) (*out.mutable_values())[name] = value;
                          return out;
                        }
                      });
  });
}

}  // namespace gazed
