#pragma once

#include <stdexcept>
#include <optional>
#include <string>
#include <vector>

namespace gazectl {

/// A command-line mistake; the message says what to type instead.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// `gazectl [--address HOST:PORT] [--domain N] [--timeout S] [--dds-interface IP]
/// [--dds-peers IP,IP] VERB [ARGS]`.
struct Args {
  std::string address = "127.0.0.1:50051";
  int domain = 0;
  double timeout_s = 5.0;         ///< for a reply, or for the next frame
  std::string dds_interface = "127.0.0.1";  ///< as gazed's dds.interface
  std::vector<std::string> dds_peers;       ///< as gazed's dds.peers
  std::string verb;               ///< "status", "health", "watch"
  std::vector<std::string> rest;  ///< the verb's own arguments
};

/// @throws UsageError.
Args ParseArgs(const std::vector<std::string>& argv);

/// Options of `watch frames [--count N] [--camera NAME]`.
struct WatchFramesArgs {
  long count = 0;                 ///< 0: until interrupted
  std::string camera = "left_eye";  ///< the simulated robot's left eye by default
};

/// Parses the arguments after "watch". @throws UsageError.
WatchFramesArgs ParseWatchFramesArgs(const std::vector<std::string>& rest);

/// Options of `headpose [--camera NAME] [--follow N]`.
struct HeadPoseArgs {
  std::string camera;  ///< empty: the camera flat-track runs on
  long follow = 0;     ///< 0: the latest pose only; N: stream the next N
};

/// Parses the arguments after "headpose". @throws UsageError.
HeadPoseArgs ParseHeadPoseArgs(const std::vector<std::string>& rest);

/// `look --azimuth DEG --elevation DEG | --pixel U V | --object ID`.
struct LookArgs {
  enum class Kind { kDirection, kPixel, kObject } kind = Kind::kDirection;
  double a = 0, b = 0;  ///< azimuth and elevation (deg), or u and v (px)
  std::string object;   ///< an egomap entry
};
LookArgs ParseLookArgs(const std::vector<std::string>& rest);

/// `gaze [--eye-time S] [--neck-time S] [--vor-gain G]`: unset ones stay as they are.
struct GazeArgs {
  std::optional<double> eye_time_s, neck_time_s, vor_gain;
};
GazeArgs ParseGazeArgs(const std::vector<std::string>& rest);

/// `watch gaze [--count N]`: N events, 0 until interrupted.
long ParseWatchGazeCount(const std::vector<std::string>& rest);

std::string Usage();

}  // namespace gazectl
