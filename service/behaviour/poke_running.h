#pragma once
// PokeBehaviour's poke in flight, shared by its two files (the operations, and the run).

#include <atomic>
#include <chrono>
#include <optional>
#include <string>

#include "service/behaviour/poke_behaviour.h"

namespace gazed {

struct PokeBehaviour::Running {
  uint64_t number = 0;
  LookTarget target;
  PokeAction action = PokeAction::kSideTap;
  std::chrono::steady_clock::time_point deadline;
  // Behind PokeBehaviour::mutex_.
  std::string cancelled;  // why, once cancelled
  bool issued = false;
  std::optional<GazeRequestError> issue_error;
  LookProgress issued_at;
  std::optional<WatchedPoke> watched;
  // The arm's path, on the control tick.
  std::atomic<bool> path_done{false};
  std::atomic<double> path_s{0};  // how far along it is
  tracking::ArmSide side = tracking::ArmSide::kLeft;
  tracking::ArmAngles rest{};
  std::string failure;  // why it stopped, for WaitUntil's callers
};

}  // namespace gazed
