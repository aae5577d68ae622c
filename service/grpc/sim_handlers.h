#pragma once

#include <functional>

#include "gaze/v1/gaze.grpc.pb.h"
#include "service/robot/robot.h"
#include "service/stages/gaze_stage.h"

namespace gazed {

/// gaze.v1.Gaze's sim-clock area: read, pause, resume, step and reset the simulated
/// robot's clock. Thread-safe.
class SimHandlers {
 public:
  /// `sim` (null when the robot is not simulated) and `gaze` (null without a robot, else
  /// started afresh on a reset) must outlive the handlers.
  SimHandlers(SimClock* sim, GazeStage* gaze) : sim_(sim), gaze_(gaze) {}

  grpc::Status GetSimClock(gaze::v1::SimClock* response);
  grpc::Status PauseSim(gaze::v1::SimClock* response);
  grpc::Status ResumeSim(gaze::v1::SimClock* response);
  grpc::Status StepSim(const gaze::v1::StepSimRequest* request, gaze::v1::SimClock* response);
  grpc::Status ResetSim(gaze::v1::SimClock* response);
  grpc::Status PersonPoke(const gaze::v1::PersonPokeRequest* request, gaze::v1::SimClock* response);
  grpc::Status PlaceSimObject(const gaze::v1::PlaceSimObjectRequest* request, gaze::v1::SimClock* response);

 private:
  /// Runs `action` on the sim and maps its errors to status codes.
  grpc::Status WithSim(const std::function<SimClockReport(SimClock&)>& action, gaze::v1::SimClock* response);

  SimClock* sim_;
  GazeStage* gaze_;
};

}  // namespace gazed
