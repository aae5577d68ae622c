#include "service/app/config.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <functional>
#include <sstream>

#include "headpose/fused/head_pose_trackers.h"
#include "service/base/net_address.h"

namespace gazed {
namespace {

std::string Quote(std::string_view text) { return "'" + std::string(text) + "'"; }

std::string_view Trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t\r");
  return text.substr(first, last - first + 1);
}

[[noreturn]] void BadValue(std::string_view key, std::string_view value,
                           std::string_view expected) {
  throw ConfigError(std::string(key) + ": " + Quote(value) + " is not " +
                    std::string(expected));
}

int ParseInt(std::string_view key, std::string_view value, int min, int max) {
  int result = 0;
  const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), result);
  const std::string expected =
      "an integer in [" + std::to_string(min) + ", " + std::to_string(max) + "]";
  if (error != std::errc() || end != value.data() + value.size() || result < min ||
      result > max) {
    BadValue(key, value, expected);
  }
  return result;
}

// A finite number in (0, max]; `what` names it in errors ("a rate in Hz").
double ParsePositive(std::string_view key, std::string_view value, double max, const char* what) {
  double result = 0;
  const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), result);
  std::ostringstream expected;
  expected << what << " in (0, " << max << "]";
  if (error != std::errc() || end != value.data() + value.size() || !std::isfinite(result) ||
      result <= 0 || result > max) {
    BadValue(key, value, expected.str());
  }
  return result;
}

bool ParseBool(std::string_view key, std::string_view value) {
  if (value == "true") return true;
  if (value == "false") return false;
  BadValue(key, value, "true or false");
}

std::string Join(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : ",") + item;
  return out;
}

std::string FormatDouble(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

struct KeySpec {
  const char* key;
  const char* help;
  std::function<void(Config&, std::string_view)> set;
  std::function<std::string(const Config&)> get;
};

const std::vector<KeySpec>& Keys() {
  static const std::vector<KeySpec> keys = {
      {"grpc.address", "gRPC listen address HOST:PORT (127.0.0.1 keeps it on this host)",
       [](Config& c, std::string_view v) {
         std::string error;
         if (!ParseHostPort(v, nullptr, nullptr, &error)) BadValue("grpc.address", v, error);
         c.grpc_address = v;
       },
       [](const Config& c) { return c.grpc_address; }},
      {"dds.domain", "DDS domain id, 0..232 (Fast DDS's default port mapping ends at 232)",
       [](Config& c, std::string_view v) { c.dds.domain = ParseInt("dds.domain", v, 0, 232); },
       [](const Config& c) { return std::to_string(c.dds.domain); }},
      {"dds.interface",
       "IPv4 address of the interface DDS uses; 127.0.0.1 = this host only, any = all "
       "interfaces with multicast discovery",
       [](Config& c, std::string_view v) {
         if (v != "any" && !IsIpv4Address(v)) BadValue("dds.interface", v, "an IPv4 address such as 192.168.1.20, or any");
         c.dds.interface = v;
       },
       [](const Config& c) { return c.dds.interface; }},
      {"dds.peers", "comma-separated IPv4 addresses of other hosts, discovered by unicast",
       [](Config& c, std::string_view v) {
         std::string bad;
         if (!ParseIpv4List(v, &c.dds.peers, &bad)) BadValue("dds.peers", bad, "an IPv4 address such as 192.168.1.20");
       },
       [](const Config& c) { return Join(c.dds.peers); }},
      {"dds.shared_memory", "use shared memory between processes on this host (UDP when /dev/shm is too small): true|false",
       [](Config& c, std::string_view v) { c.dds.shared_memory = ParseBool("dds.shared_memory", v); },
       [](const Config& c) { return std::string(c.dds.shared_memory ? "true" : "false"); }},
      {"dds.shm_segment_mib", "shared-memory segment per participant, MiB, 1..256 (must hold a few whole frames)",
       [](Config& c, std::string_view v) { c.dds.shm_segment_mib = ParseInt("dds.shm_segment_mib", v, 1, 256); },
       [](const Config& c) { return std::to_string(c.dds.shm_segment_mib); }},
      {"camera.source",
       "frame source: sim (the simulated robot's eyes) | remote (the eyes of a robot served "
       "over DDS, e.g. by robot-sim) | test_scene | video",
       [](Config& c, std::string_view v) {
         const std::optional<CameraSource> source = ParseCameraSource(v);
         if (!source) BadValue("camera.source", v, "sim, remote, test_scene or video");
         c.camera.source = *source;
       },
       [](const Config& c) { return std::string(CameraSourceName(c.camera.source)); }},
      {"robot.scene", "scene file of the simulated robot's world (robot_sim/scenes/README.md)",
       [](Config& c, std::string_view v) {
         if (v.empty()) BadValue("robot.scene", v, "a scene file path");
         c.sim.scene_path = v;
       },
       [](const Config& c) { return c.sim.scene_path; }},
      {"sim.mode", "simulation clock: realtime | fast (as fast as it goes) | paused (lock-step: moves only when a client steps it)",
       [](Config& c, std::string_view v) {
         const std::optional<SimMode> mode = ParseSimMode(v);
         if (!mode) BadValue("sim.mode", v, "realtime, fast or paused");
         c.sim.mode = *mode;
       },
       [](const Config& c) { return std::string(SimModeName(c.sim.mode)); }},
      {"sim.push_every_s", "a scripted poke every this many sim seconds: objects in turn struck across the table (soak tests); 0 never",
       [](Config& c, std::string_view v) {
         c.sim.push_every_s = v == "0" ? 0 : ParsePositive("sim.push_every_s", v, 3600, "seconds (0 for never)");
       },
       [](const Config& c) { return FormatDouble(c.sim.push_every_s); }},
      {"camera.fov_deg", "horizontal field of view of the cameras (the simulated eyes; taken as a video's or a remote robot's by flat-track), degrees, (0, 170]",
       [](Config& c, std::string_view v) { c.camera.fov_deg = ParsePositive("camera.fov_deg", v, 170, "an angle in degrees"); },
       [](const Config& c) { return FormatDouble(c.camera.fov_deg); }},
      {"camera.video_path", "video file for camera.source = video (any format OpenCV decodes, e.g. .avi)",
       [](Config& c, std::string_view v) { c.camera.video_path = v; },
       [](const Config& c) { return c.camera.video_path; }},
      {"camera.loop", "restart a video at its end: true|false",
       [](Config& c, std::string_view v) { c.camera.loop = ParseBool("camera.loop", v); },
       [](const Config& c) { return std::string(c.camera.loop ? "true" : "false"); }},
      {"camera.width", "generated and simulated frame width, pixels, 16..4096 (video frames keep their own)",
       [](Config& c, std::string_view v) { c.camera.width = ParseInt("camera.width", v, 16, 4096); },
       [](const Config& c) { return std::to_string(c.camera.width); }},
      {"camera.height", "generated and simulated frame height, pixels, 16..4096",
       [](Config& c, std::string_view v) { c.camera.height = ParseInt("camera.height", v, 16, 4096); },
       [](const Config& c) { return std::to_string(c.camera.height); }},
      {"camera.rate_hz", "frame rate, Hz, (0, 1000]",
       [](Config& c, std::string_view v) { c.camera.rate_hz = ParsePositive("camera.rate_hz", v, 1000, "a rate in Hz"); },
       [](const Config& c) { return FormatDouble(c.camera.rate_hz); }},
      {"camera.name", "camera name: topic rt/gazed/<name>/image_raw, frame <name>_optical_frame",
       [](Config& c, std::string_view v) {
         if (v.empty() || v.find_first_not_of("abcdefghijklmnopqrstuvwxyz0123456789_") != std::string_view::npos) {
           BadValue("camera.name", v, "a name of lower-case letters, digits and _");
         }
         c.camera.name = v;
       },
       [](const Config& c) { return c.camera.name; }},
      {"headpose.camera", "camera the head pose tracker (headpose.tracker) runs on: a camera name, empty for the first (left_eye on a robot), or none",
       [](Config& c, std::string_view v) { c.headpose_camera = v; },
       [](const Config& c) { return c.headpose_camera; }},
      {"headpose.tracker", "head pose tracker: flat-track (thesis 8.7), landmarks (dlib's 68 points + solvePnP) or fused (the two in one filter)",
       [](Config& c, std::string_view v) {
         const auto& names = headpose::HeadPoseTrackerNames();
         if (std::find(names.begin(), names.end(), v) == names.end()) BadValue("headpose.tracker", v, "flat-track, landmarks or fused");
         c.headpose_tracker = v;
       },
       [](const Config& c) { return c.headpose_tracker; }},
      {"egomap.path", "the egomap's SQLite file (thesis 8.6): empty for $XDG_STATE_HOME/gazed/egomap.sqlite (~/.local/state/gazed/egomap.sqlite), :memory: for none kept",
       [](Config& c, std::string_view v) { c.egomap_path = v; },
       [](const Config& c) { return c.egomap_path; }},
      {"pokes.path", "the SQLite file of finished pokes and their masks (thesis ch. 3): empty for $XDG_STATE_HOME/gazed/pokes.sqlite (~/.local/state/gazed/pokes.sqlite), :memory: for none kept",
       [](Config& c, std::string_view v) { c.pokes_path = v; },
       [](const Config& c) { return c.pokes_path; }},
      {"pokes.idle_every_s", "idle poking (thesis 3.3): this many robot seconds after the last poke, with no client holding the head, poke what attention tracks; 0 never",
       [](Config& c, std::string_view v) {
         c.poke_idle_every_s = v == "0" ? 0 : ParsePositive("pokes.idle_every_s", v, 3600, "seconds (0 for never)");
       },
       [](const Config& c) { return FormatDouble(c.poke_idle_every_s); }},
      {"events.replay", "events the result stream keeps for a client that resumes after a reconnect (Subscribe's after_sequence), 100..1000000",
       [](Config& c, std::string_view v) { c.events_replay = static_cast<size_t>(ParseInt("events.replay", v, 100, 1000000)); },
       [](const Config& c) { return std::to_string(c.events_replay); }},
      {"status.rate_hz", "heartbeat rate on rt/gazed/status, Hz, (0, 100]",
       [](Config& c, std::string_view v) { c.status_rate_hz = ParsePositive("status.rate_hz", v, 100, "a rate in Hz"); },
       [](const Config& c) { return FormatDouble(c.status_rate_hz); }},
      {"log.level", "lowest log level written: debug | info | warn | error",
       [](Config& c, std::string_view v) {
         if (!ParseLogLevel(v, &c.log_level)) BadValue("log.level", v, "debug, info, warn or error");
       },
       [](const Config& c) { return std::string(LogLevelName(c.log_level)); }},
  };
  return keys;
}

}  // namespace

std::vector<ConfigKeyDoc> ConfigKeyDocs() {
  const Config defaults;
  std::vector<ConfigKeyDoc> docs;
  for (const auto& spec : Keys()) docs.push_back({spec.key, spec.get(defaults), spec.help});
  return docs;
}

void SetConfigValue(Config* config, std::string_view key, std::string_view value) {
  for (const auto& spec : Keys()) {
    if (key == spec.key) {
      spec.set(*config, value);
      return;
    }
  }
  throw ConfigError("unknown key " + Quote(key) + " (gazed --help lists the keys)");
}

void ApplyConfigText(Config* config, std::string_view text, std::string_view origin) {
  int line_number = 0;
  while (!text.empty()) {
    const auto newline = text.find('\n');
    std::string_view line = text.substr(0, newline);
    text = newline == std::string_view::npos ? "" : text.substr(newline + 1);
    ++line_number;
    line = Trim(line.substr(0, line.find('#')));
    if (line.empty()) continue;
    const std::string where = std::string(origin) + ":" + std::to_string(line_number) + ": ";
    const auto equals = line.find('=');
    if (equals == std::string_view::npos) {
      throw ConfigError(where + "expected 'key = value', got " + Quote(line));
    }
    try {
      SetConfigValue(config, Trim(line.substr(0, equals)), Trim(line.substr(equals + 1)));
    } catch (const ConfigError& error) {
      throw ConfigError(where + error.what());
    }
  }
}

void ApplyConfigFile(Config* config, const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw ConfigError("cannot read config file " + Quote(path));
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) throw ConfigError("cannot read config file " + Quote(path));
  ApplyConfigText(config, text.str(), path);
}

void ValidateConfig(const Config& config) {
  std::string error;
  if (!config.camera.IsValid(&error) || !config.sim.IsValid(&error) || !config.dds.IsValid(&error))
    throw ConfigError(error);
}

std::string FormatConfig(const Config& config) {
  std::string text;
  for (const auto& spec : Keys()) {
    text += std::string("# ") + spec.help + "\n" + spec.key + " = " + spec.get(config) + "\n";
  }
  return text;
}

}  // namespace gazed
