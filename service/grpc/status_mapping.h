#pragma once

#include <grpcpp/support/status.h>

namespace gazed {

/// The canonical status for the exception being handled (call inside a catch): a request
/// error keeps its own code (GazeRequestError), std::invalid_argument is INVALID_ARGUMENT,
/// std::out_of_range OUT_OF_RANGE, an egomap that cannot be read or written UNAVAILABLE,
/// a sim clock in the wrong state FAILED_PRECONDITION, anything else INTERNAL; each with
/// the exception's message.
grpc::Status StatusOfCurrentException();

/// Runs a handler's body so that no exception escapes it: every one becomes a status.
template <typename Body>
grpc::Status Guarded(Body&& body) noexcept {
  try {
    return body();
  } catch (...) {
    return StatusOfCurrentException();
  }
}

}  // namespace gazed
