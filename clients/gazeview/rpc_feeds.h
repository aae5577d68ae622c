#pragma once

#include <atomic>
#include <memory>
#include <string>
#include <thread>

#include <grpcpp/grpcpp.h>

#include "clients/gazeview/live_clients.h"

namespace gazeview {

/// What the page learns from gazed over gRPC: status, the sim clock, the egomap and the
/// words, polled twice a second; and every event but head poses from `Subscribe`, resumed
/// from the last sequence number after gazed restarts or the stream breaks.
/// Each is a JSON text message {"type": "status" | "clock" | "egomap" | "words" | "event",
/// ...}; a failed poll is {"type": "gazed", "reachable": false, "message": ...}.
class RpcFeeds {
 public:
  RpcFeeds(std::shared_ptr<grpc::Channel> channel, LiveClients* live);
  RpcFeeds(const RpcFeeds&) = delete;
  RpcFeeds& operator=(const RpcFeeds&) = delete;
  /// Stops polling and cancels the stream.
  ~RpcFeeds();

 private:
  void Poll();
  void FollowEvents();

  std::shared_ptr<grpc::Channel> channel_;
  LiveClients* live_;
  std::atomic<bool> stopping_{false};
  std::mutex stream_mutex_;
  grpc::ClientContext* stream_context_ = nullptr;  // the open Subscribe, for TryCancel at the end
  std::thread poller_, events_;
};

}  // namespace gazeview
