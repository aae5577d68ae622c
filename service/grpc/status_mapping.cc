#include "service/grpc/status_mapping.h"

#include <stdexcept>
#include <string>

#include <grpcpp/support/error_details.h>

#include "google/rpc/error_details.pb.h"
#include "google/rpc/status.pb.h"

#include "service/behaviour/find_behaviour.h"
#include "service/behaviour/lexicon.h"
#include "service/behaviour/poke_behaviour.h"
#include "service/robot/robot.h"
#include "service/stages/gaze_stage.h"
#include "tracking/egomap.h"

namespace gazed {
namespace {

const char* ReasonOf(GazeRequestError::Code code) {
  switch (code) {
    case GazeRequestError::Code::kInvalid: return "INVALID_TARGET";
    case GazeRequestError::Code::kUnreachable: return "OUT_OF_REACH";
    case GazeRequestError::Code::kUnknownTarget: return "UNKNOWN_TARGET";
    case GazeRequestError::Code::kNotReady: return "NOT_READY";
    case GazeRequestError::Code::kDeadline: return "DEADLINE";
    case GazeRequestError::Code::kSuperseded: return "SUPERSEDED";
    case GazeRequestError::Code::kShuttingDown: return "SHUTTING_DOWN";
  }
  return "UNKNOWN";
}

const char* ReasonOf(NamingError::Code code) {
  switch (code) {
    case NamingError::Code::kInvalid: return "INVALID_WORD";
    case NamingError::Code::kConflict: return "WORD_TAKEN";
    case NamingError::Code::kUnknownWord: return "UNKNOWN_WORD";
  }
  return "UNKNOWN";
}

const char* ReasonOf(FindError::Code code) {
  switch (code) {
    case FindError::Code::kNeverNamed: return "NEVER_NAMED";
    case FindError::Code::kGone: return "GONE";
    case FindError::Code::kNeverSeen: return "NEVER_SEEN";
    case FindError::Code::kNotReady: return "NOT_READY";
    case FindError::Code::kDeadline: return "DEADLINE";
    case FindError::Code::kSuperseded: return "SUPERSEDED";
    case FindError::Code::kCancelled: return "CANCELLED";
    case FindError::Code::kShuttingDown: return "SHUTTING_DOWN";
  }
  return "UNKNOWN";
}

grpc::StatusCode CodeOf(GazeRequestError::Code code) {
  switch (code) {
    case GazeRequestError::Code::kInvalid: return grpc::StatusCode::INVALID_ARGUMENT;
    case GazeRequestError::Code::kUnreachable: return grpc::StatusCode::OUT_OF_RANGE;
    case GazeRequestError::Code::kUnknownTarget: return grpc::StatusCode::NOT_FOUND;
    case GazeRequestError::Code::kNotReady: return grpc::StatusCode::FAILED_PRECONDITION;
    case GazeRequestError::Code::kDeadline: return grpc::StatusCode::DEADLINE_EXCEEDED;
    case GazeRequestError::Code::kSuperseded: return grpc::StatusCode::ABORTED;
    case GazeRequestError::Code::kShuttingDown: return grpc::StatusCode::UNAVAILABLE;
  }
  return grpc::StatusCode::UNKNOWN;
}

grpc::StatusCode CodeOf(NamingError::Code code) {
  switch (code) {
    case NamingError::Code::kInvalid: return grpc::StatusCode::INVALID_ARGUMENT;
    case NamingError::Code::kConflict: return grpc::StatusCode::FAILED_PRECONDITION;
    case NamingError::Code::kUnknownWord: return grpc::StatusCode::NOT_FOUND;
  }
  return grpc::StatusCode::UNKNOWN;
}

grpc::StatusCode CodeOf(FindError::Code code) {
  switch (code) {
    case FindError::Code::kNeverNamed:
    case FindError::Code::kGone:
    case FindError::Code::kNeverSeen: return grpc::StatusCode::NOT_FOUND;
    case FindError::Code::kNotReady: return grpc::StatusCode::FAILED_PRECONDITION;
    case FindError::Code::kDeadline: return grpc::StatusCode::DEADLINE_EXCEEDED;
    case FindError::Code::kSuperseded: return grpc::StatusCode::ABORTED;
    case FindError::Code::kCancelled: return grpc::StatusCode::CANCELLED;
    case FindError::Code::kShuttingDown: return grpc::StatusCode::UNAVAILABLE;
  }
  return grpc::StatusCode::UNKNOWN;
}

}  // namespace

grpc::Status Failure(grpc::StatusCode code, const std::string& message, const std::string& reason,
                     const std::string& field) {
  google::rpc::ErrorInfo info;
  info.set_reason(reason);
  info.set_domain("gazed");
  if (!field.empty()) (*info.mutable_metadata())["field"] = field;
  google::rpc::Status status;
  status.set_code(code);
  status.set_message(message);
  status.add_details()->PackFrom(info);
  if (!field.empty()) {
    google::rpc::BadRequest bad_request;
    google::rpc::BadRequest::FieldViolation* violation = bad_request.add_field_violations();
    violation->set_field(field);
    violation->set_description(message);
    status.add_details()->PackFrom(bad_request);
  }
  grpc::Status out;
  grpc::SetErrorDetails(status, &out);
  return out;
}

grpc::Status StatusOfCurrentException() {
  try {
    throw;
  } catch (const GazeRequestError& error) {
    return Failure(CodeOf(error.code()), error.what(), ReasonOf(error.code()), error.field());
  } catch (const NamingError& error) {
    return Failure(CodeOf(error.code()), error.what(), ReasonOf(error.code()), "word");
  } catch (const FindError& error) {
    const bool about_the_word = error.code() == FindError::Code::kNeverNamed;
    return Failure(CodeOf(error.code()), error.what(), ReasonOf(error.code()), about_the_word ? "word" : "");
  } catch (const PokeBusy& error) {
    return Failure(grpc::StatusCode::FAILED_PRECONDITION, error.what(), "POKE_BUSY");
  } catch (const PokeStoreError& error) {
    return Failure(grpc::StatusCode::UNAVAILABLE, std::string("the poke store cannot be used: ") + error.what(),
                   "STORE_UNAVAILABLE");
  } catch (const tracking::EgomapError& error) {
    return Failure(grpc::StatusCode::UNAVAILABLE, std::string("the egomap cannot be used: ") + error.what(),
                   "EGOMAP_UNAVAILABLE");
  } catch (const SimStateError& error) {
    return Failure(grpc::StatusCode::FAILED_PRECONDITION, error.what(), "SIM_STATE");
  } catch (const SimNotFound& error) {
    return Failure(grpc::StatusCode::NOT_FOUND, error.what(), "UNKNOWN_SIM_OBJECT", "object");
  } catch (const std::invalid_argument& error) {
    return Failure(grpc::StatusCode::INVALID_ARGUMENT, error.what(), "INVALID_ARGUMENT");
  } catch (const std::out_of_range& error) {
    return Failure(grpc::StatusCode::OUT_OF_RANGE, error.what(), "OUT_OF_RANGE");
  } catch (const std::exception& error) {
    return Failure(grpc::StatusCode::INTERNAL, std::string("internal error: ") + error.what(), "INTERNAL");
  } catch (...) {
    return Failure(grpc::StatusCode::INTERNAL, "internal error of an unknown kind", "INTERNAL");
  }
}

}  // namespace gazed
