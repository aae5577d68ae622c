// No exception escapes a gRPC handler: each kind becomes its canonical code, with the
// exception's message for the person who reads it.
#include "service/grpc/status_mapping.h"

#include <stdexcept>

#include <gtest/gtest.h>

#include "service/robot/robot.h"
#include "service/stages/gaze_stage.h"
#include "tracking/egomap.h"

namespace gazed {
namespace {

template <typename Exception>
grpc::Status StatusOf(const Exception& thrown) {
  return Guarded([&]() -> grpc::Status { throw thrown; });
}

TEST(StatusMappingTest, EveryExceptionBecomesACanonicalCodeWithItsMessage) {
  using Code = GazeRequestError::Code;
  const struct {
    grpc::Status status;
    grpc::StatusCode code;
    std::string message;
  } cases[] = {
      {StatusOf(GazeRequestError(Code::kInvalid, "bad pixel")), grpc::StatusCode::INVALID_ARGUMENT, "bad pixel"},
      {StatusOf(GazeRequestError(Code::kUnreachable, "too far")), grpc::StatusCode::OUT_OF_RANGE, "too far"},
      {StatusOf(GazeRequestError(Code::kUnknownTarget, "no such")), grpc::StatusCode::NOT_FOUND, "no such"},
      {StatusOf(GazeRequestError(Code::kNotReady, "no frame")), grpc::StatusCode::FAILED_PRECONDITION, "no frame"},
      {StatusOf(GazeRequestError(Code::kDeadline, "late")), grpc::StatusCode::DEADLINE_EXCEEDED, "late"},
      {StatusOf(GazeRequestError(Code::kSuperseded, "newer")), grpc::StatusCode::ABORTED, "newer"},
      {StatusOf(GazeRequestError(Code::kShuttingDown, "bye")), grpc::StatusCode::UNAVAILABLE, "bye"},
      {StatusOf(tracking::EgomapError("disk full")), grpc::StatusCode::UNAVAILABLE,
       "the egomap cannot be used: disk full"},
      {StatusOf(SimStateError("running")), grpc::StatusCode::FAILED_PRECONDITION, "running"},
      {StatusOf(std::invalid_argument("gain 3")), grpc::StatusCode::INVALID_ARGUMENT, "gain 3"},
      {StatusOf(std::out_of_range("index 9")), grpc::StatusCode::OUT_OF_RANGE, "index 9"},
      {StatusOf(std::runtime_error("boom")), grpc::StatusCode::INTERNAL, "internal error: boom"},
      {StatusOf(42), grpc::StatusCode::INTERNAL, "internal error of an unknown kind"},
  };
  for (const auto& c : cases) {
    EXPECT_EQ(c.status.error_code(), c.code) << c.message;
    EXPECT_EQ(c.status.error_message(), c.message);
  }
  EXPECT_TRUE(Guarded([] { return grpc::Status::OK; }).ok());
}

}  // namespace
}  // namespace gazed
