#include "service/grpc/status_mapping.h"

#include <stdexcept>
#include <string>

#include "service/behaviour/find_behaviour.h"
#include "service/behaviour/lexicon.h"
#include "service/behaviour/poke_behaviour.h"
#include "service/robot/robot.h"
#include "service/stages/gaze_stage.h"
#include "tracking/egomap.h"

namespace gazed {
namespace {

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

grpc::Status StatusOfCurrentException() {
  try {
    throw;
  } catch (const GazeRequestError& error) {
    return {CodeOf(error.code()), error.what()};
  } catch (const NamingError& error) {
    return {CodeOf(error.code()), error.what()};
  } catch (const FindError& error) {
    return {CodeOf(error.code()), error.what()};
  } catch (const PokeBusy& error) {
    return {grpc::StatusCode::FAILED_PRECONDITION, error.what()};
  } catch (const PokeStoreError& error) {
    return {grpc::StatusCode::UNAVAILABLE, std::string("the poke store cannot be used: ") + error.what()};
  } catch (const tracking::EgomapError& error) {
    return {grpc::StatusCode::UNAVAILABLE, std::string("the egomap cannot be used: ") + error.what()};
  } catch (const SimStateError& error) {
    return {grpc::StatusCode::FAILED_PRECONDITION, error.what()};
  } catch (const SimNotFound& error) {
    return {grpc::StatusCode::NOT_FOUND, error.what()};
  } catch (const std::invalid_argument& error) {
    return {grpc::StatusCode::INVALID_ARGUMENT, error.what()};
  } catch (const std::out_of_range& error) {
    return {grpc::StatusCode::OUT_OF_RANGE, error.what()};
  } catch (const std::exception& error) {
    return {grpc::StatusCode::INTERNAL, std::string("internal error: ") + error.what()};
  } catch (...) {
    return {grpc::StatusCode::INTERNAL, "internal error of an unknown kind"};
  }
}

}  // namespace gazed
