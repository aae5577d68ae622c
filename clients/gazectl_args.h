#pragma once

#include <cstdint>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "clients/tools/flags.h"

namespace gazectl {

/// A command-line mistake; the message says what to type instead.
using UsageError = gazed::tools::UsageError;

/// `gazectl [--address HOST:PORT] [--domain N] [--timeout S] [--dds-interface IP]
/// [--dds-peers IP,IP] VERB [ARGS]`.
struct Args {
  std::string address = "127.0.0.1:50051";
  int domain = 0;
  double timeout_s = 5.0;         ///< for a reply, a whole --count or --follow, or the next frame
  std::string dds_interface = "127.0.0.1";  ///< as gazed's dds.interface
  std::vector<std::string> dds_peers;       ///< as gazed's dds.peers
  std::string verb;               ///< "status", "health", "watch", ...
  std::vector<std::string> rest;  ///< the verb's own arguments
};

/// The options gazectl takes before the verb (names without "--"), all with a value.
extern const std::set<std::string> kGlobalOptions;

/// Args from the global options, parsed up to the verb. @throws UsageError.
Args ParseArgs(const gazed::tools::Flags& flags);
/// The same from the command line without argv[0]. @throws UsageError.
Args ParseArgs(const std::vector<std::string>& argv);

/// `sim time|pause|resume|reset|step N|step --frames N`.
struct SimArgs {
  std::string action;   ///< time, pause, resume, reset or step
  uint32_t steps = 0;   ///< step N: physics steps
  uint32_t frames = 0;  ///< step --frames N: camera frames
  std::string object;   ///< person-poke: the scene object the person's hand strikes
  std::optional<double> direction_deg;  ///< person-poke --direction; unset: towards the robot
  std::optional<double> x_m, y_m;       ///< place OBJECT --x X --y Y (world, m); unset: take it away
};

/// Parses the arguments after "sim". @throws UsageError.
SimArgs ParseSimArgs(const std::vector<std::string>& rest);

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

/// `look --azimuth DEG --elevation DEG | --pixel U V | --object ID | --person`.
struct LookArgs {
  enum class Kind { kDirection, kPixel, kObject, kPerson } kind = Kind::kDirection;
  double a = 0, b = 0;  ///< azimuth and elevation (deg), or u and v (px)
  std::string object;   ///< an egomap entry
};

/// Parses the arguments after "look". @throws UsageError.
LookArgs ParseLookArgs(const std::vector<std::string>& rest);

/// `gaze [--eye-time S] [--neck-time S] [--vor-gain G]`: unset ones stay as they are.
struct GazeArgs {
  std::optional<double> eye_time_s, neck_time_s, vor_gain;
};

/// Parses the arguments after "gaze". @throws UsageError.
GazeArgs ParseGazeArgs(const std::vector<std::string>& rest);

/// `watch gaze [--count N]`: N events, 0 until interrupted. @throws UsageError.
long ParseWatchGazeCount(const std::vector<std::string>& rest);

/// `snapshot [--out DIR]`: where to write the PNGs, created if missing.
struct SnapshotArgs {
  std::string out = ".";
};

/// Parses the arguments after "snapshot". @throws UsageError.
SnapshotArgs ParseSnapshotArgs(const std::vector<std::string>& rest);

/// `poke [--pixel U V | --azimuth DEG --elevation DEG | --object ID] [--action A] [--out DIR]`
/// or `poke --cancel ID`.
struct PokeArgs {
  LookArgs target;             ///< kind kPerson is not a poke target
  std::string action;          ///< side-tap, back-slap, pull-in, push-away, watch; "" for side-tap
  double watch_for_s = 0;      ///< watch: how long to wait for someone else's poke; 0 for gazed's default
  std::string out;             ///< where to write the result's PNGs; "" for none
  std::string cancel;          ///< a poke id to cancel instead
};

/// Parses the arguments after "poke". @throws UsageError.
PokeArgs ParsePokeArgs(const std::vector<std::string>& rest);

/// `pokes [--limit N]`: the last N finished pokes (all if 0).
int ParsePokesLimit(const std::vector<std::string>& rest);

/// `object ID [--out DIR] [--forget]`: one object of the object memory.
struct ObjectArgs {
  std::string id;       ///< "objects/<n>"; a bare number is taken as one
  std::string out;      ///< where to write its average, prototype and views as PNGs; "" for none
  bool forget = false;  ///< ForgetObject instead
};

/// Parses the arguments after "object". @throws UsageError.
ObjectArgs ParseObjectArgs(const std::vector<std::string>& rest);

/// `name WORD [--object ID | --egomap ID] [--move | --correct]`, or `name WORD --forget`.
struct NameArgs {
  std::string word;
  std::string object;  ///< "objects/<n>" (a bare number is taken as one) or "person"; "" for none
  std::string egomap;  ///< an egomap entry; "" for none (neither: what the robot fixates)
  bool move = false, correct = false, forget = false;
};

/// Parses the arguments after "name". @throws UsageError.
NameArgs ParseNameArgs(const std::vector<std::string>& rest);

/// `events [--kind K[,K]] [--object ID] [--after N --incarnation I] [--count N]`.
struct EventsArgs {
  std::vector<std::string> kinds;  ///< kinds or areas; none: all
  std::string object;              ///< only events about this; "" all
  uint64_t after = 0;              ///< resume after this sequence number; 0: from now
  std::string incarnation;         ///< the run `after` came from
  long count = 0;                  ///< stop after this many; 0: until Ctrl-C
};

/// Parses the arguments after "events". @throws UsageError.
EventsArgs ParseEventsArgs(const std::vector<std::string>& rest);

/// What `gazectl --help` prints.
std::string Usage();

}  // namespace gazectl
