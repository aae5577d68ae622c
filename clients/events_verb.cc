// The events verb: the one result stream (Subscribe), a line per event.
#include <cstdio>

#include "clients/grpc_call.h"
#include "clients/verbs.h"
#include "gaze/v1/gaze.grpc.pb.h"

namespace gazectl {

int RunEvents(const Args& args) {
  const EventsArgs options = ParseEventsArgs(args.rest);
  const auto channel = Connect(args);
  grpc::ClientContext context;
  if (options.count > 0) SetDeadline(args, &context);  // without --count: until interrupted
  gaze::v1::SubscribeRequest request;
  for (const std::string& kind : options.kinds) request.add_kinds(kind);
  request.set_object(options.object);
  request.set_after_sequence(options.after);
  request.set_incarnation(options.incarnation);
  request.set_max_events(static_cast<uint32_t>(options.count));
  auto reader = gaze::v1::Gaze::NewStub(channel)->Subscribe(&context, request);
  long received = 0;
  for (gaze::v1::Event e; reader->Read(&e); ++received) {
    if (received == 0) std::printf("incarnation %s (resume with --after N --incarnation %s)\n", e.incarnation().c_str(), e.incarnation().c_str());
    std::string values;
    for (const auto& [name, value] : e.values()) values += " " + name + "=" + std::to_string(value).substr(0, 8);
    std::printf("%8llu %9.3f s  %-24s %-11s %s%s\n", static_cast<unsigned long long>(e.sequence()), e.time_s(), e.kind().c_str(),
                e.object().c_str(), e.detail().c_str(), values.c_str());
    std::fflush(stdout);
  }
  return FinishStream(args, reader->Finish(), received, options.count, "events", *channel);
}

}  // namespace gazectl
