#include "clients/gazeview/rpc_feeds.h"

#include <chrono>
#include <utility>

#include <nlohmann/json.hpp>

#include "clients/gazeview/grpc_bridge.h"
#include "clients/grpc_call.h"
#include "gaze/v1/gaze.grpc.pb.h"

namespace gazeview {
namespace {

constexpr auto kPollPeriod = std::chrono::milliseconds(500);
constexpr auto kCallTimeout = std::chrono::seconds(2);

// {"type": type, type: message as protobuf JSON}
std::string Wrapped(const char* type, const google::protobuf::Message& message) {
  return std::string(R"({"type":")") + type + R"(",")" + type + R"(":)" + PageJson(message) + "}";
}

std::string Unreachable(const grpc::Status& status) {
  return nlohmann::json{{"type", "gazed"},
                        {"reachable", false},
                        {"code", gazectl::CodeName(status.error_code())},
                        {"message", status.error_message()}}
      .dump();
}

template <typename Request, typename Reply, typename Method>
bool PollOne(gaze::v1::Gaze::Stub& stub, Method method, const char* type, LiveClients* live) {
  grpc::ClientContext context;
  context.set_deadline(std::chrono::system_clock::now() + kCallTimeout);
  Request request;
  Reply reply;
  const grpc::Status status = (stub.*method)(&context, request, &reply);
  if (!status.ok()) {
    live->PublishText("gazed", Unreachable(status), 1);
    return false;
  }
  live->PublishText(type, Wrapped(type, reply), 1);
  return true;
}

}  // namespace

RpcFeeds::RpcFeeds(std::shared_ptr<grpc::Channel> channel, LiveClients* live)
    : channel_(std::move(channel)), live_(live), poller_([this] { Poll(); }), events_([this] { FollowEvents(); }) {}

RpcFeeds::~RpcFeeds() {
  stopping_ = true;
  {
    std::lock_guard<std::mutex> lock(stream_mutex_);
    if (stream_context_ != nullptr) stream_context_->TryCancel();
  }
  poller_.join();
  events_.join();
}

void RpcFeeds::Poll() {
  namespace v1 = gaze::v1;
  v1::Gaze::Stub stub(channel_);
  while (!stopping_) {
    const auto next = std::chrono::steady_clock::now() + kPollPeriod;
    const bool reachable = PollOne<v1::GetStatusRequest, v1::Status>(stub, &v1::Gaze::Stub::GetStatus, "status", live_) &&
                           PollOne<v1::GetSimClockRequest, v1::SimClock>(stub, &v1::Gaze::Stub::GetSimClock, "clock", live_) &&
                           PollOne<v1::GetEgomapRequest, v1::Egomap>(stub, &v1::Gaze::Stub::GetEgomap, "egomap", live_) &&
                           PollOne<v1::ListWordsRequest, v1::ListWordsResponse>(stub, &v1::Gaze::Stub::ListWords,
                                                                               "words", live_);
    if (reachable) live_->PublishText("gazed", R"({"type":"gazed","reachable":true})", 1);
    while (!stopping_ && std::chrono::steady_clock::now() < next) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

void RpcFeeds::FollowEvents() {
  gaze::v1::Gaze::Stub stub(channel_);
  gaze::v1::SubscribeRequest request;
  for (const char* kind : {"segmentation", "recognition", "egomap", "naming", "find", "gaze"}) request.add_kinds(kind);
  while (!stopping_) {
    grpc::ClientContext context;
    {
      std::lock_guard<std::mutex> lock(stream_mutex_);
      if (stopping_) return;
      stream_context_ = &context;
    }
    auto reader = stub.Subscribe(&context, request);
    gaze::v1::Event event;
    while (reader->Read(&event)) {
      request.set_after_sequence(event.sequence());
      request.set_incarnation(event.incarnation());
      live_->PublishText("event", Wrapped("event", event), 100);
    }
    const grpc::Status status = reader->Finish();
    {
      std::lock_guard<std::mutex> lock(stream_mutex_);
      stream_context_ = nullptr;
    }
    // Past the replay buffer, or another run of gazed: start again from now.
    if (status.error_code() == grpc::StatusCode::OUT_OF_RANGE) {
      request.set_after_sequence(0);
      request.clear_incarnation();
    }
    for (int i = 0; i < 20 && !stopping_; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

}  // namespace gazeview
