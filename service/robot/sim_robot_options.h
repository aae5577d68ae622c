#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace gazed {

/// How the simulation clock runs (key sim.mode).
enum class SimMode {
  kRealtime,  ///< one sim second per wall second
  kFast,      ///< as fast as it goes, waiting for frames to be taken
  kPaused,    ///< lock-step: moves only when a client steps it
};

const char* SimModeName(SimMode mode);
/// The mode named `name` ("realtime", "fast", "paused"), or nullopt.
std::optional<SimMode> ParseSimMode(std::string_view name);

/// The simulation section of the configuration (keys robot.scene and sim.*; documented
/// once, in the key table of service/app/config.cc). The eyes take camera.*.
struct SimRobotOptions {
  std::string scene_path = GAZED_SCENE_DIR "/four_objects.json";
  SimMode mode = SimMode::kRealtime;
  /// A scripted poke every this many sim seconds (soak tests, until the arms poke of
  /// their own accord); 0 never; [0, 3600].
  double push_every_s = 0;

  /// True if every field is in range; else false with the offending key and value in `error`.
  bool IsValid(std::string* error) const;
};

}  // namespace gazed
