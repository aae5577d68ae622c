#pragma once

#include <stdexcept>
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

std::string Usage();

}  // namespace gazectl
