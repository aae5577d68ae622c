#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "service/base/config_error.h"
#include "service/base/log.h"
#include "service/camera/camera_options.h"
#include "service/dds/dds_participant.h"
#include "service/robot/sim_robot_options.h"

namespace gazed {

/// Everything gazed can be configured with, in sections that the parts it configures take
/// whole (the DDS participant, the camera, the simulated robot). Every field has a default;
/// each key's meaning and range is written once, in the key table (config.cc), which
/// `gazed --help` and service/app/gazed.conf.example show.
struct Config {
  std::string grpc_address = "127.0.0.1:50051";
  DdsOptions dds;
  CameraOptions camera;
  SimRobotOptions sim;
  std::string headpose_camera;  ///< a camera's name, "" for the first, "none"
  std::string headpose_tracker = "flat-track";  ///< one of headpose::HeadPoseTrackerNames()
  std::string egomap_path;      ///< "" for the XDG state directory's egomap.sqlite
  std::string pokes_path;       ///< "" for the XDG state directory's pokes.sqlite
  double poke_idle_every_s = 0; ///< idle poking's period, robot s; 0 off
  size_t events_replay = 20000; ///< events the result stream keeps for resuming clients
  double status_rate_hz = 1.0;
  LogLevel log_level = LogLevel::kInfo;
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

/// Checks what single keys cannot (camera.source = video needs camera.video_path): every
/// section's IsValid(). @throws ConfigError.
void ValidateConfig(const Config& config);

/// The configuration as config-file text, every key, for `gazed --print-config`.
std::string FormatConfig(const Config& config);

}  // namespace gazed
