#pragma once

#include <string>

#include <grpcpp/support/status.h>

namespace gazed {

/// A failed call's status, carrying google.rpc.Status details a program can act on: an
/// ErrorInfo (`reason`, domain "gazed", metadata "field" when `field` is given) and, for a
/// named request field, a BadRequest saying what is wrong with it.
grpc::Status Failure(grpc::StatusCode code, const std::string& message, const std::string& reason,
                     const std::string& field = {});

/// The canonical status for the exception being handled (call inside a catch): a request
/// error keeps its own code (GazeRequestError), std::invalid_argument is INVALID_ARGUMENT,
/// std::out_of_range OUT_OF_RANGE, an egomap that cannot be read or written UNAVAILABLE,
/// a sim clock in the wrong state FAILED_PRECONDITION, anything else INTERNAL; each with
/// the exception's message, a reason from its kind and the request field it names.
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
