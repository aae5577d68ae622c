#pragma once

#include <chrono>
#include <cstdint>
#include <optional>

#include <grpcpp/grpcpp.h>

namespace gazed {

/// Serves a server-streaming call: writes what `next(deadline)` returns (an
/// std::optional<Message>, empty when nothing came before `deadline`) until `limit`
/// messages (0: no limit), the client cancels, or it goes away. Waits are short, so a
/// cancelled call or a shutting-down server is noticed promptly.
template <typename Message, typename Next>
grpc::Status PollStream(grpc::ServerContext* context, grpc::ServerWriter<Message>* writer, uint32_t limit, Next next) {
  for (uint32_t sent = 0; limit == 0 || sent < limit;) {
    if (context->IsCancelled()) return grpc::Status::CANCELLED;
    const std::optional<Message> message = next(std::chrono::steady_clock::now() + std::chrono::milliseconds(100));
    if (!message) continue;
    if (!writer->Write(*message)) return grpc::Status::CANCELLED;  // the client went away
    ++sent;
  }
  return grpc::Status::OK;
}

}  // namespace gazed
