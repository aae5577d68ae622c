#include "gazectl_args.h"

#include <charconv>
#include <sstream>

#include "config.h"
#include "net_address.h"

namespace gazectl {
namespace {

template <typename T>
T ParseNumber(const std::string& flag, const std::string& text, T min, T max) {
  T value{};
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size() || !(value >= min) ||
      !(value <= max)) {
    std::ostringstream message;
    message << flag << ": '" << text << "' is not a number in [" << min << ", " << max << "]";
    throw UsageError(message.str());
  }
  return value;
}

// The DDS flags take gazed's own config syntax, checked by gazed's own parser.
void SetDdsOption(const std::string& flag, const std::string& value, Args* args) {
  gazed::Config config;
  config.dds_interface = args->dds_interface;
  config.dds_peers = args->dds_peers;
  try {
    gazed::SetConfigValue(&config, flag == "--dds-interface" ? "dds.interface" : "dds.peers", value);
  } catch (const gazed::ConfigError& error) {
    throw UsageError(flag + ": " + error.what());
  }
  args->dds_interface = config.dds_interface;
  args->dds_peers = config.dds_peers;
}

// Hands each `--flag value` pair of rest[first..] to `take`, which returns false for a flag
// it does not know.
template <typename Take>
void ForEachFlagValue(const std::vector<std::string>& rest, size_t first, const std::string& verb, Take take) {
  for (size_t i = first; i < rest.size(); i += 2) {
    const std::string& flag = rest[i];
    if (i + 1 >= rest.size()) throw UsageError(flag + " needs a value");
    if (!take(flag, rest[i + 1])) throw UsageError("unknown option '" + flag + "' for " + verb);
  }
}

}  // namespace

Args ParseArgs(const std::vector<std::string>& argv) {
  Args args;
  size_t i = 0;
  for (; i < argv.size() && argv[i].starts_with("-"); ++i) {
    const std::string& flag = argv[i];
    if (flag == "--help" || flag == "-h") {
      args.verb = "help";
      return args;
    }
    if (i + 1 >= argv.size()) throw UsageError(flag + " needs a value");
    const std::string& value = argv[++i];
    if (flag == "--address") {
      std::string why;
      if (!gazed::ParseHostPort(value, nullptr, nullptr, &why)) {
        throw UsageError("--address: '" + value + "' is not " + why);
      }
      args.address = value;
    } else if (flag == "--domain") {
      args.domain = ParseNumber<int>(flag, value, 0, 232);
    } else if (flag == "--timeout") {
      args.timeout_s = ParseNumber<double>(flag, value, 0.001, 3600.0);
    } else if (flag == "--dds-interface" || flag == "--dds-peers") {
      SetDdsOption(flag, value, &args);
    } else {
      throw UsageError("unknown option '" + flag + "'");
    }
  }
  if (i == argv.size()) throw UsageError("no verb given");
  args.verb = argv[i];
  args.rest.assign(argv.begin() + static_cast<long>(i) + 1, argv.end());
  return args;
}

WatchFramesArgs ParseWatchFramesArgs(const std::vector<std::string>& rest) {
  if (rest.empty() || rest[0] != "frames") {
    throw UsageError("watch needs a stream: 'watch frames [--count N] [--camera NAME]' or 'watch gaze [--count N]'");
  }
  WatchFramesArgs watch;
  ForEachFlagValue(rest, 1, "watch frames", [&](const std::string& flag, const std::string& value) {
    if (flag == "--count") watch.count = ParseNumber<long>(flag, value, 1, 1'000'000'000);
    else if (flag == "--camera") watch.camera = value;
    else return false;
    return true;
  });
  return watch;
}

HeadPoseArgs ParseHeadPoseArgs(const std::vector<std::string>& rest) {
  HeadPoseArgs headpose;
  ForEachFlagValue(rest, 0, "headpose", [&](const std::string& flag, const std::string& value) {
    if (flag == "--camera") headpose.camera = value;
    else if (flag == "--follow") headpose.follow = ParseNumber<long>(flag, value, 1, 1'000'000'000);
    else return false;
    return true;
  });
  return headpose;
}

LookArgs ParseLookArgs(const std::vector<std::string>& rest) {
  LookArgs look;
  const std::string usage = "look needs --azimuth DEG --elevation DEG, --pixel U V or --object ID";
  if (rest.empty()) throw UsageError(usage);
  if (rest[0] == "--pixel" && rest.size() == 3) {
    look.kind = LookArgs::Kind::kPixel;
    look.a = ParseNumber<double>("--pixel", rest[1], -1e6, 1e6);
    look.b = ParseNumber<double>("--pixel", rest[2], -1e6, 1e6);
  } else if (rest[0] == "--object" && rest.size() == 2) {
    look.kind = LookArgs::Kind::kObject;
    look.object = rest[1];
  } else if (rest.size() == 4) {
    bool azimuth = false, elevation = false;
    for (size_t i = 0; i < 4; i += 2) {
      if (rest[i] == "--azimuth") look.a = ParseNumber<double>(rest[i], rest[i + 1], -360.0, 360.0), azimuth = true;
      else if (rest[i] == "--elevation") look.b = ParseNumber<double>(rest[i], rest[i + 1], -360.0, 360.0), elevation = true;
    }
    if (!azimuth || !elevation) throw UsageError(usage);
  } else {
    throw UsageError(usage);
  }
  return look;
}

GazeArgs ParseGazeArgs(const std::vector<std::string>& rest) {
  GazeArgs gaze;
  ForEachFlagValue(rest, 0, "gaze", [&](const std::string& flag, const std::string& value) {
    if (flag == "--eye-time") gaze.eye_time_s = ParseNumber<double>(flag, value, 0.0, 100.0);
    else if (flag == "--neck-time") gaze.neck_time_s = ParseNumber<double>(flag, value, 0.0, 100.0);
    else if (flag == "--vor-gain") gaze.vor_gain = ParseNumber<double>(flag, value, 0.0, 100.0);
    else return false;
    return true;
  });
  return gaze;
}

long ParseWatchGazeCount(const std::vector<std::string>& rest) {
  if (rest.size() == 1) return 0;
  if (rest.size() == 3 && rest[1] == "--count") return ParseNumber<long>("--count", rest[2], 1, 1'000'000'000);
  throw UsageError("usage: watch gaze [--count N]");
}

std::string Usage() {
  return "usage: gazectl [--address HOST:PORT] [--domain N] [--timeout S]\n"
         "               [--dds-interface IP] [--dds-peers IP,IP] VERB\n"
         "\n"
         "  --address HOST:PORT  gazed's gRPC address (127.0.0.1:50051)\n"
         "  --domain N           DDS domain of gazed's streams (0)\n"
         "  --timeout S          seconds to wait for a reply or the next frame (5)\n"
         "  --dds-interface IP   interface for DDS, as gazed's dds.interface (127.0.0.1)\n"
         "  --dds-peers IP,IP    other hosts to discover, as gazed's dds.peers (none)\n"
         "\n"
         "verbs:\n"
         "  status                                  version, uptime, frame rate, modules\n"
         "  health                                  gRPC health of gazed (SERVING or not)\n"
         "  sim pause|resume|step N|time|reset      the simulated robot's clock (lock-step)\n"
         "  watch frames [--count N] [--camera NAME]\n"
         "                                          receive frames over DDS, print rate,\n"
         "                                          latency and drops; exit 0 after N\n"
         "  headpose [--camera NAME] [--follow N]   flat-track's head pose (yaw, pitch, roll,\n"
         "                                          flat-track coordinates); N: stream N poses\n"
         "  look --azimuth DEG --elevation DEG      turn the gaze (torso frame) and wait for fixation\n"
         "  look --pixel U V | --object ID          ... to a left-eye pixel, or an egomap entry\n"
         "  egomap                                  what was seen where and when\n"
         "  gaze [--eye-time S] [--neck-time S] [--vor-gain G]\n"
         "                                          the gaze state; set the controller's settings\n"
         "  watch gaze [--count N]                  gaze events as they happen\n"
         "\n"
         "exit codes: 0 ok, 1 gazed unreachable or failing, 2 bad command line\n";
}

}  // namespace gazectl
