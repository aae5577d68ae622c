// gaze.v1.Gaze's sim-clock calls.
#include "service/grpc/sim_handlers.h"

#include <cmath>

#include "service/grpc/status_mapping.h"

namespace gazed {

grpc::Status SimHandlers::WithSim(const std::function<SimClockReport(SimClock&)>& action,
                                  gaze::v1::SimClock* response) {
  if (sim_ == nullptr) {
    return Failure(grpc::StatusCode::FAILED_PRECONDITION,
                   "no sim clock: the robot is not simulated in this process (camera.source = sim has one)", "NO_SIM");
  }
  try {
    const SimClockReport clock = action(*sim_);
    response->set_sim_time_s(clock.sim_time_s);
    response->set_physics_steps(clock.physics_steps);
    response->set_step_size_s(clock.physics_step_s);
    response->set_paused(clock.paused);
    response->set_mode(clock.mode);
    response->set_real_time_factor(clock.real_time_factor);
    return grpc::Status::OK;
  } catch (...) {
    return StatusOfCurrentException();
  }
}

grpc::Status SimHandlers::GetSimClock(gaze::v1::SimClock* response) {
  return Guarded([&]() -> grpc::Status {
    return WithSim([](SimClock& sim) { return sim.Clock(); }, response);
  });
}

grpc::Status SimHandlers::PauseSim(gaze::v1::SimClock* response) {
  return Guarded([&]() -> grpc::Status {
    return WithSim([](SimClock& sim) { return sim.Pause(); }, response);
  });
}

grpc::Status SimHandlers::ResumeSim(gaze::v1::SimClock* response) {
  return Guarded([&]() -> grpc::Status {
    return WithSim([](SimClock& sim) { return sim.Resume(); }, response);
  });
}

grpc::Status SimHandlers::StepSim(const gaze::v1::StepSimRequest* request, gaze::v1::SimClock* response) {
  return Guarded([&]() -> grpc::Status {
    return WithSim([request](SimClock& sim) { return sim.Step(request->steps()); }, response);
  });
}

grpc::Status SimHandlers::ResetSim(gaze::v1::SimClock* response) {
  return Guarded([&]() -> grpc::Status {
    return WithSim([this](SimClock& sim) {
      const SimClockReport clock = sim.Reset();
      if (gaze_ != nullptr) gaze_->Reset();  // its clock, targets and motions were the old world's
      return clock;
    }, response);
  });
}

grpc::Status SimHandlers::PersonPoke(const gaze::v1::PersonPokeRequest* request, gaze::v1::SimClock* response) {
  return Guarded([&]() -> grpc::Status {
    const double direction_deg = request->has_direction_deg() ? request->direction_deg() : 180;
    return WithSim([&](SimClock& sim) { return sim.PersonPoke(request->object(), direction_deg * M_PI / 180); }, response);
  });
}

grpc::Status SimHandlers::PlaceSimObject(const gaze::v1::PlaceSimObjectRequest* request, gaze::v1::SimClock* response) {
  return Guarded([&]() -> grpc::Status {
    using Request = gaze::v1::PlaceSimObjectRequest;
    if (request->place_case() == Request::PLACE_NOT_SET || (request->place_case() == Request::kAway && !request->away())) {
      return Failure(grpc::StatusCode::INVALID_ARGUMENT, "PlaceSimObject needs a place: table {x, y} (world, m) or away = true",
                     "NO_PLACE", "place");
    }
    std::optional<Eigen::Vector2d> xy;
    if (request->has_table()) xy = Eigen::Vector2d(request->table().x(), request->table().y());
    return WithSim([&](SimClock& sim) { return sim.PlaceObject(request->object(), xy); }, response);
  });
}

}  // namespace gazed
