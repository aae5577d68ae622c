#pragma once

#include <condition_variable>
#include <deque>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include "frame_source.h"
#include "robot_sim/robot_model.h"

namespace gazed {

/// A request the simulation clock cannot take now (stepping while it runs).
class SimStateError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The simulation clock as clients see it.
struct SimClockReport {
  double sim_time_s = 0;
  uint64_t physics_steps = 0;
  double physics_step_s = 0.001;
  bool paused = false;
  std::string mode;            ///< as configured: realtime, fast, paused
  double real_time_factor = 0; ///< sim seconds per wall second, last second
};

/// Runs the simulated robot for the service on its own thread: physics at 1 kHz, the eye
/// cameras rendered every 1 / camera_rate_hz of sim time. "realtime" paces the physics to
/// the wall clock, "fast" runs it flat out, "paused" moves only on Step(). Frames are
/// stamped with sim time. All methods are thread-safe.
class SimRunner {
 public:
  struct Options {
    std::string scene_path;
    std::string mode = "realtime";  ///< realtime | fast | paused
    double camera_rate_hz = 30;
    int width = 320, height = 240;
    double horizontal_fov_deg = 60;
  };

  /// Loads the scene and starts the thread (which makes the GL context).
  /// @throws ConfigError for a bad scene file, std::runtime_error if rendering fails.
  explicit SimRunner(const Options& options);
  ~SimRunner();  // stops the thread

  /// The frames of one eye; call once per eye. Next() blocks until the sim renders one.
  std::unique_ptr<FrameSource> EyeSource(sim::Eye eye);

  SimClockReport Clock() const;
  SimClockReport Pause();
  SimClockReport Resume();
  /// Advances `steps` physics steps and waits for them. @throws SimStateError if running,
  /// std::invalid_argument for steps outside [1, 100000].
  SimClockReport Step(uint32_t steps);
  SimClockReport Reset();

  std::string description() const { return "sim:" + options_.scene_path; }
  int width() const { return options_.width; }
  int height() const { return options_.height; }

  struct State;  // shared with the eye sources

 private:
  Options options_;
  std::shared_ptr<State> state_;
  std::jthread thread_;
};

}  // namespace gazed
