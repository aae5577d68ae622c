#pragma once
// PokeBehaviour's poke in flight, shared by its two files (the operations, and the run).

#include <atomic>
#include <chrono>
#include <memory>
#include <optional>
#include <string>

#include "service/behaviour/poke_behaviour.h"

namespace gazed {

/// One arm's joint angles in `state`.
tracking::ArmAngles ArmAnglesOf(const RobotState& state, tracking::ArmSide side);

// Shared: callbacks that may come after the poke has ended (a look issued late, a
// preemption racing the release) hold it alive.
struct PokeBehaviour::Running : std::enable_shared_from_this<PokeBehaviour::Running> {
  uint64_t number = 0;
  LookTarget target;
  PokeAction action = PokeAction::kSideTap;
  double watch_s = 0;  // kWatch: robot seconds to wait
  bool idle = false;   // started by idle poking, not a request
  std::chrono::steady_clock::time_point deadline;
  uint64_t head_grant = 0, arms_grant = 0;
  PokeStage end_stage = PokeStage::kFailed;  // how it ends, once a phase says so
  std::string end_message;
  // Set by Fixate and Locate: the held head's view and pose, and where the target is.
  std::optional<GazeView> view;
  RobotState held;
  Eigen::Isometry3d X_TorsoLeft = Eigen::Isometry3d::Identity();
  std::optional<Eigen::Vector3d> target_Torso;
  std::string locate_failure;
  // Behind PokeBehaviour::mutex_.
  std::string cancelled;  // why, once cancelled
  bool issued = false;
  std::optional<GazeRequestError> issue_error;
  LookProgress issued_at;
  std::optional<WatchedPoke> watched;
  // The arm's path, on the control tick.
  std::atomic<bool> path_done{false};
  std::atomic<double> path_s{0};  // how far along it is
  std::atomic<double> path_started_s{0};  // robot clock
  ArmPath path;  // the strike's, once planned
  bool arm_moved = false;
  std::string failure;  // why it stopped, for WaitUntil's callers
};

}  // namespace gazed
