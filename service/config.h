#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "log.h"

namespace gazed {

/// Everything gazed can be configured with. Every field has a default; the file format,
/// the key names and the defaults are listed by `gazed --help` and in
/// service/gazed.conf.example.
struct Config {
  /// gRPC listen address, HOST:PORT. 127.0.0.1 keeps the API on this machine.
  std::string grpc_address = "127.0.0.1:50051";
  /// DDS domain id, 0..232 (Fast DDS's default port mapping ends at 232).
  int dds_domain = 0;
  /// IPv4 address of the interface DDS discovery and data use; "127.0.0.1" keeps
  /// everything on this host, "any" uses every interface with multicast discovery.
  std::string dds_interface = "127.0.0.1";
  /// Other hosts' IPv4 addresses, discovered by unicast (no multicast needed).
  std::vector<std::string> dds_peers;
  /// Shared-memory transport between processes on this host (falls back to UDP when
  /// /dev/shm has too little space).
  bool dds_shared_memory = true;
  /// Shared-memory segment per participant, MiB; must hold a few whole frames.
  int dds_shm_segment_mib = 8;
  /// "sim" (the simulated robot's eye cameras), "test_scene" (generated, moving shapes)
  /// or "video" (camera.video_path).
  std::string camera_source = "sim";
  /// Scene file of the simulated robot's world (robot_sim/scenes/README.md).
  std::string robot_scene = GAZED_SCENE_DIR "/four_objects.json";
  /// Simulation clock: "realtime", "fast" (as fast as it goes) or "paused" (lock-step:
  /// moves only when a client steps it).
  std::string sim_mode = "realtime";
  double sim_push_every_s = 0;  ///< SimRobot::Options::push_every_s
  /// Horizontal field of view of the cameras, degrees, (0, 170]: the simulated eyes',
  /// and what flat-track takes a video's or a remote robot's to be.
  double camera_fov_deg = 60;
  /// Video file read by the "video" source (any format OpenCV decodes, e.g. .avi).
  std::string camera_video_path;
  /// Whether a video source starts again at the end instead of stopping.
  bool camera_loop = true;
  /// Size of generated and simulated frames, pixels (video frames keep their own size).
  int camera_width = 320;
  int camera_height = 240;
  /// Frame rate, Hz, 0 < rate <= 1000.
  double camera_rate_hz = 30.0;
  /// Camera name: topic rt/gazed/<name>/image_raw, frame id <name>_optical_frame.
  std::string camera_name = "camera";
  /// Camera flat-track runs on (thesis 8.7): a camera's name, "" for the first camera
  /// (left_eye on a robot), or "none".
  std::string headpose_camera;
  /// The egomap's SQLite file (thesis 8.6); "" for $XDG_STATE_HOME/gazed/egomap.sqlite
  /// (~/.local/state/gazed/egomap.sqlite), ":memory:" for one that is not kept.
  std::string egomap_path;
  /// Heartbeat rate on rt/gazed/status, Hz, 0 < rate <= 100.
  double status_rate_hz = 1.0;
  /// Lowest log level written: debug, info, warn, error.
  LogLevel log_level = LogLevel::kInfo;
};

/// A configuration mistake, with a message that names the key, the value and the fix.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One configuration key as documented: name, default value as text, meaning.
struct ConfigKeyDoc {
  std::string key;
  std::string default_value;
  std::string help;
};

/// All keys in documentation order, defaults taken from Config{}.
std::vector<ConfigKeyDoc> ConfigKeyDocs();

/// Sets `key` to `value` (text as in a config file).
/// @throws ConfigError for an unknown key or a value out of range.
void SetConfigValue(Config* config, std::string_view key, std::string_view value);

/// Applies a config file's text: `key = value` lines, `#` comments, blank lines.
/// `origin` names the text in errors (a file path). @throws ConfigError.
void ApplyConfigText(Config* config, std::string_view text, std::string_view origin);

/// Reads and applies a config file. @throws ConfigError if it cannot be read or is wrong.
void ApplyConfigFile(Config* config, const std::string& path);

/// Checks what single keys cannot (camera.source=video needs camera.video_path).
/// @throws ConfigError.
void ValidateConfig(const Config& config);

/// The configuration as config-file text, every key, for `gazed --print-config`.
std::string FormatConfig(const Config& config);

}  // namespace gazed
