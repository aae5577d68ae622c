#include "service/robot/sim_robot_options.h"

#include <sstream>

namespace gazed {

const char* SimModeName(SimMode mode) {
  switch (mode) {
    case SimMode::kRealtime: return "realtime";
    case SimMode::kFast: return "fast";
    case SimMode::kPaused: return "paused";
  }
  return "?";
}

std::optional<SimMode> ParseSimMode(std::string_view name) {
  for (SimMode m : {SimMode::kRealtime, SimMode::kFast, SimMode::kPaused})
    if (name == SimModeName(m)) return m;
  return std::nullopt;
}

bool SimRobotOptions::IsValid(std::string* error) const {
  std::ostringstream out;
  if (scene_path.empty()) out << "robot.scene is empty: a scene file path is needed; ";
  if (!(push_every_s >= 0 && push_every_s <= 3600)) out << "sim.push_every_s " << push_every_s << " is not in [0, 3600]; ";
  std::string text = out.str();
  if (text.empty()) return true;
  if (error != nullptr) *error = text.substr(0, text.size() - 2);
  return false;
}

}  // namespace gazed
