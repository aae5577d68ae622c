#include "clients/gazectl_args.h"

#include <algorithm>
#include <sstream>

#include "service/base/net_address.h"

namespace gazectl {
namespace {

using gazed::tools::Flags;

constexpr int kMaxCount = 1'000'000'000;
constexpr int kMaxSimSteps = 100'000;  // StepSim's limit (gaze.proto)

// The DDS flags take gazed's dds.interface and dds.peers syntax.
void SetDdsOption(const std::string& name, const std::string& value, Args* args) {
  const std::string example = " is not an IPv4 address such as 192.168.1.20";
  if (name == "dds-interface") {
    if (value != "any" && !gazed::IsIpv4Address(value)) throw UsageError("--dds-interface: '" + value + "'" + example + ", or any");
    args->dds_interface = value;
    return;
  }
  std::string bad;
  if (!gazed::ParseIpv4List(value, &args->dds_peers, &bad)) throw UsageError("--dds-peers: '" + bad + "'" + example);
}

// The verb's options: rest[first..], every one taking a value.
Flags VerbFlags(const std::vector<std::string>& rest, size_t first, const std::set<std::string>& options) {
  return Flags(std::vector<std::string>(rest.begin() + static_cast<long>(std::min(first, rest.size())), rest.end()),
               options, {});
}

}  // namespace

const std::set<std::string> kGlobalOptions = {"address", "domain", "timeout", "dds-interface", "dds-peers"};

Args ParseArgs(const Flags& flags) {
  Args args;
  if (flags.Has("address")) {
    const std::string value = flags.String("address", "");
    std::string why;
    if (!gazed::ParseHostPort(value, nullptr, nullptr, &why)) {
      throw UsageError("--address: '" + value + "' is not " + why);
    }
    args.address = value;
  }
  args.domain = flags.Int("domain", args.domain, 0, 232);
  args.timeout_s = flags.Double("timeout", args.timeout_s, 0.001, 3600.0);
  for (const char* name : {"dds-interface", "dds-peers"})
    if (flags.Has(name)) SetDdsOption(name, flags.String(name, ""), &args);
  if (flags.rest().empty()) throw UsageError("no verb given");
  args.verb = flags.rest()[0];
  args.rest.assign(flags.rest().begin() + 1, flags.rest().end());
  return args;
}

Args ParseArgs(const std::vector<std::string>& argv) {
  return ParseArgs(Flags(argv, kGlobalOptions, {}, Flags::Positional::kStop));
}

SimArgs ParseSimArgs(const std::vector<std::string>& rest) {
  SimArgs sim;
  sim.action = rest.empty() ? "" : rest[0];
  const bool plain = sim.action == "time" || sim.action == "pause" || sim.action == "resume" || sim.action == "reset";
  if (plain && rest.size() == 1) return sim;
  if (sim.action == "step" && rest.size() == 2) {
    sim.steps = static_cast<uint32_t>(gazed::tools::ParseInt("sim step", rest[1], 1, kMaxSimSteps));
    return sim;
  }
  if (sim.action == "step" && rest.size() == 3 && rest[1] == "--frames") {
    sim.frames = static_cast<uint32_t>(gazed::tools::ParseInt("sim step --frames", rest[2], 1, kMaxSimSteps));
    return sim;
  }
  if (sim.action == "person-poke" && rest.size() >= 2 && rest[1].rfind("--", 0) != 0) {
    sim.object = rest[1];
    const Flags flags = VerbFlags(rest, 2, {"direction"});
    if (flags.Has("direction")) sim.direction_deg = flags.Double("direction", 180, -360, 360);
    return sim;
  }
  if (sim.action == "place" && rest.size() >= 2 && rest[1].rfind("--", 0) != 0) {
    sim.object = rest[1];
    const Flags flags(std::vector<std::string>(rest.begin() + 2, rest.end()), {"x", "y"}, {"away"});
    if (flags.Has("away") == (flags.Has("x") || flags.Has("y")) || flags.Has("x") != flags.Has("y")) {
      throw UsageError("sim place OBJECT takes --x X --y Y (on the table, m) or --away");
    }
    if (flags.Has("x")) sim.x_m = flags.Double("x", 0, -10, 10);
    if (flags.Has("y")) sim.y_m = flags.Double("y", 0, -10, 10);
    return sim;
  }
  throw UsageError(
      "sim needs one of: time, pause, resume, reset, step N (physics steps), step --frames N, "
      "person-poke OBJECT [--direction DEG], place OBJECT --x X --y Y | --away");
}

WatchFramesArgs ParseWatchFramesArgs(const std::vector<std::string>& rest) {
  if (rest.empty() || rest[0] != "frames") {
    throw UsageError("watch needs a stream: 'watch frames [--count N] [--camera NAME]' or 'watch gaze [--count N]'");
  }
  const Flags flags = VerbFlags(rest, 1, {"count", "camera"});
  WatchFramesArgs watch;
  watch.count = flags.Int("count", 0, 1, kMaxCount);
  watch.camera = flags.String("camera", watch.camera);
  return watch;
}

HeadPoseArgs ParseHeadPoseArgs(const std::vector<std::string>& rest) {
  const Flags flags = VerbFlags(rest, 0, {"camera", "follow"});
  HeadPoseArgs headpose;
  headpose.camera = flags.String("camera", "");
  headpose.follow = flags.Int("follow", 0, 1, kMaxCount);
  return headpose;
}

LookArgs ParseLookArgs(const std::vector<std::string>& rest) {
  using gazed::tools::ParseDouble;
  LookArgs look;
  const std::string usage = "look needs --azimuth DEG --elevation DEG, --pixel U V, --object ID or --person";
  if (!rest.empty() && rest[0] == "--pixel") {
    if (rest.size() != 3) throw UsageError(usage);
    look.kind = LookArgs::Kind::kPixel;
    look.a = ParseDouble("--pixel", rest[1], -1e6, 1e6);
    look.b = ParseDouble("--pixel", rest[2], -1e6, 1e6);
    return look;
  }
  if (rest.size() == 1 && rest[0] == "--person") {
    look.kind = LookArgs::Kind::kPerson;
    return look;
  }
  const Flags flags = VerbFlags(rest, 0, {"azimuth", "elevation", "object"});
  if (flags.Has("object") && rest.size() == 2) {
    look.kind = LookArgs::Kind::kObject;
    look.object = flags.String("object", "");
  } else if (flags.Has("azimuth") && flags.Has("elevation") && rest.size() == 4) {
    look.a = flags.Double("azimuth", 0, -360.0, 360.0);
    look.b = flags.Double("elevation", 0, -360.0, 360.0);
  } else {
    throw UsageError(usage);
  }
  return look;
}

GazeArgs ParseGazeArgs(const std::vector<std::string>& rest) {
  const Flags flags = VerbFlags(rest, 0, {"eye-time", "neck-time", "vor-gain"});
  GazeArgs gaze;
  if (flags.Has("eye-time")) gaze.eye_time_s = flags.Double("eye-time", 0, 0.0, 100.0);
  if (flags.Has("neck-time")) gaze.neck_time_s = flags.Double("neck-time", 0, 0.0, 100.0);
  if (flags.Has("vor-gain")) gaze.vor_gain = flags.Double("vor-gain", 0, 0.0, 100.0);
  return gaze;
}

long ParseWatchGazeCount(const std::vector<std::string>& rest) {
  return VerbFlags(rest, 1, {"count"}).Int("count", 0, 1, kMaxCount);
}

SnapshotArgs ParseSnapshotArgs(const std::vector<std::string>& rest) {
  SnapshotArgs snapshot;
  snapshot.out = VerbFlags(rest, 0, {"out"}).String("out", snapshot.out);
  if (snapshot.out.empty()) throw UsageError("--out needs a directory");
  return snapshot;
}

PokeArgs ParsePokeArgs(const std::vector<std::string>& rest) {
  const std::string usage =
      "poke needs --pixel U V, --azimuth DEG --elevation DEG or --object ID (and may take --action A, "
      "--watch-for S, --out DIR), or --cancel ID";
  PokeArgs poke;
  std::vector<std::string> options;
  bool has_target = false;
  for (size_t i = 0; i < rest.size(); ++i) {
    if (rest[i] != "--pixel") {
      options.push_back(rest[i]);
      continue;
    }
    if (i + 2 >= rest.size()) throw UsageError("--pixel needs U and V");
    poke.target.kind = LookArgs::Kind::kPixel;
    poke.target.a = gazed::tools::ParseDouble("--pixel", rest[i + 1], -1e6, 1e6);
    poke.target.b = gazed::tools::ParseDouble("--pixel", rest[i + 2], -1e6, 1e6);
    has_target = true;
    i += 2;
  }
  const Flags flags = VerbFlags(options, 0, {"azimuth", "elevation", "object", "action", "watch-for", "out", "cancel"});
  poke.cancel = flags.String("cancel", "");
  poke.action = flags.String("action", "");
  poke.out = flags.String("out", "");
  if (flags.Has("object")) {
    poke.target.kind = LookArgs::Kind::kObject;
    poke.target.object = flags.String("object", "");
    has_target = true;
  } else if (flags.Has("azimuth") || flags.Has("elevation")) {
    if (!flags.Has("azimuth") || !flags.Has("elevation")) throw UsageError("--azimuth and --elevation go together");
    poke.target.kind = LookArgs::Kind::kDirection;
    poke.target.a = flags.Double("azimuth", 0, -360.0, 360.0);
    poke.target.b = flags.Double("elevation", 0, -360.0, 360.0);
    has_target = true;
  }
  if (!poke.cancel.empty() ? has_target : !has_target) throw UsageError(usage);
  const std::set<std::string> actions = {"", "side-tap", "back-slap", "pull-in", "push-away", "watch"};
  if (!actions.count(poke.action)) {
    throw UsageError("--action '" + poke.action + "': side-tap, back-slap, pull-in, push-away or watch");
  }
  if (flags.Has("watch-for")) {
    if (poke.action != "watch") throw UsageError("--watch-for goes with --action watch");
    poke.watch_for_s = flags.Double("watch-for", 0, 1, 600);
  }
  return poke;
}

int ParsePokesLimit(const std::vector<std::string>& rest) {
  return static_cast<int>(VerbFlags(rest, 0, {"limit"}).Int("limit", 20, 0, 1000));
}

ObjectArgs ParseObjectArgs(const std::vector<std::string>& rest) {
  if (rest.empty() || rest[0].empty() || rest[0][0] == '-') throw UsageError("object needs an id, e.g. gazectl object objects/0");
  ObjectArgs object;
  object.id = rest[0].find_first_not_of("0123456789") == std::string::npos ? "objects/" + rest[0] : rest[0];
  const Flags flags(std::vector<std::string>(rest.begin() + 1, rest.end()), {"out"}, {"forget"});
  object.out = flags.String("out", "");
  object.forget = flags.Has("forget");
  if (flags.Has("out") && object.out.empty()) throw UsageError("--out needs a directory");
  if (object.forget && !object.out.empty()) throw UsageError("--forget takes no --out");
  return object;
}

NameArgs ParseNameArgs(const std::vector<std::string>& rest) {
  if (rest.empty() || rest[0].empty() || rest[0][0] == '-') throw UsageError("name needs a word, e.g. gazectl name ball");
  NameArgs name;
  name.word = rest[0];
  const Flags flags(std::vector<std::string>(rest.begin() + 1, rest.end()), {"object", "egomap"}, {"move", "correct", "forget"});
  name.object = flags.String("object", "");
  if (!name.object.empty() && name.object.find_first_not_of("0123456789") == std::string::npos) name.object = "objects/" + name.object;
  name.egomap = flags.String("egomap", "");
  name.move = flags.Has("move");
  name.correct = flags.Has("correct");
  name.forget = flags.Has("forget");
  if ((flags.Has("object") && name.object.empty()) || (flags.Has("egomap") && name.egomap.empty())) {
    throw UsageError("--object and --egomap need an id");
  }
  if (!name.object.empty() && !name.egomap.empty()) throw UsageError("name takes --object or --egomap, not both");
  if (name.move && name.correct) throw UsageError("name takes --move or --correct, not both");
  if (name.forget && (name.move || name.correct || !name.object.empty() || !name.egomap.empty())) {
    throw UsageError("name WORD --forget takes nothing else");
  }
  return name;
}

EventsArgs ParseEventsArgs(const std::vector<std::string>& rest) {
  const Flags flags = VerbFlags(rest, 0, {"kind", "object", "after", "incarnation", "count"});
  EventsArgs events;
  std::stringstream kinds(flags.String("kind", ""));
  for (std::string kind; std::getline(kinds, kind, ',');) {
    if (!kind.empty()) events.kinds.push_back(kind);
  }
  events.object = flags.String("object", "");
  const std::string after = flags.String("after", "0");
  if (after.empty() || after.find_first_not_of("0123456789") != std::string::npos || after.size() > 19) {
    throw UsageError("--after needs a sequence number, e.g. --after 120");
  }
  events.after = std::stoull(after);
  events.incarnation = flags.String("incarnation", "");
  events.count = flags.Int("count", 0, 1, kMaxCount);
  return events;
}

std::string Usage() {
  return "usage: gazectl [--address HOST:PORT] [--domain N] [--timeout S]\n"
         "               [--dds-interface IP] [--dds-peers IP,IP] VERB\n"
         "\n"
         "  --address HOST:PORT  gazed's gRPC address (127.0.0.1:50051)\n"
         "  --domain N           DDS domain of gazed's streams (0)\n"
         "  --timeout S          seconds to wait for a reply, for all N of a --count or\n"
         "                       --follow, and (watch frames) for the next frame (5)\n"
         "  --dds-interface IP   interface for DDS, as gazed's dds.interface (127.0.0.1)\n"
         "  --dds-peers IP,IP    other hosts to discover, as gazed's dds.peers (none)\n"
         "\n"
         "verbs:\n"
         "  status                                  version, uptime, frame rate, modules\n"
         "  health                                  gRPC health of gazed (SERVING or not)\n"
         "  sim time|pause|resume|reset             the simulated robot's clock (lock-step)\n"
         "  sim step N                              advance a paused sim by N physics steps\n"
         "                                          (1 ms each), not frames\n"
         "  sim step --frames N                     ... by N camera frames (N x the steps per\n"
         "                                          frame, from the cameras' rate)\n"
         "  sim place OBJECT --x X --y Y | --away    move a scene object by hand, to world\n"
         "                                          (X, Y) m on the table, or take it away\n"
         "  sim person-poke OBJECT [--direction DEG]\n"
         "                                          the simulated person's hand strikes a\n"
         "                                          scene object (e.g. car) towards DEG (0\n"
         "                                          away from the robot; default 180, towards\n"
         "                                          it): see poke --action watch\n"
         "  watch frames [--count N] [--camera NAME]\n"
         "                                          receive frames over DDS, print rate,\n"
         "                                          latency and drops each second; exit 0\n"
         "                                          after N, without --count run until Ctrl-C\n"
         "  headpose [--camera NAME] [--follow N]   flat-track's head pose (yaw, pitch, roll,\n"
         "                                          flat-track coordinates); N: stream N poses\n"
         "  look --azimuth DEG --elevation DEG      turn the gaze (torso frame) and wait for fixation\n"
         "  look --pixel U V | --object ID          ... to a left-eye pixel, or an egomap entry\n"
         "  look --person                           ... to the person's face (where it was last seen)\n"
         "  egomap                                  where each known object and the person\n"
         "                                          were last seen; recent fixations\n"
         "  gaze [--eye-time S] [--neck-time S] [--vor-gain G]\n"
         "                                          the gaze state; set the controller's settings\n"
         "  watch gaze [--count N]                  gaze events as they happen; without --count\n"
         "                                          until Ctrl-C\n"
         "  snapshot [--out DIR]                    what gazed sees now, as PNGs in DIR (the\n"
         "                                          current directory; created if missing):\n"
         "                                          left.png, right.png (the eyes), attention.png\n"
         "                                          (the attention map's heat map), target.png\n"
         "                                          (the left eye, the tracker's target marked)\n"
         "  poke --object ID | --pixel U V | --azimuth DEG --elevation DEG\n"
         "       [--action side-tap|back-slap|pull-in|push-away] [--out DIR]\n"
         "                                          strike the target and cut it out of the\n"
         "                                          scene (thesis ch. 3): shows each stage,\n"
         "                                          prints the result; with --out writes\n"
         "                                          mask.png, strip.png (figure 3-11) and the\n"
         "                                          frames; waits up to 120 s (or --timeout,\n"
         "                                          if longer); Ctrl-C leaves the poke running\n"
         "       --action watch [--watch-for S]     strike nothing: fixate the target, hold\n"
         "                                          still and cut it out when someone else\n"
         "                                          pokes it (thesis 6.4; up to S s, default 30)\n"
         "  poke --cancel ID                        stop a poke in flight: the arm retracts\n"
         "  pokes [--limit N]                       the last N finished pokes (20; 0: all)\n"
         "  objects                                 the objects learned from pokes (thesis ch. 5)\n"
         "  object ID [--out DIR]                   one object: its views and when it was seen;\n"
         "                                          DIR gets its average, prototype and views\n"
         "  object ID --forget                      forget it: no longer recognised\n"
         "  recognise [--out DIR]                   the known objects in the left eye's latest\n"
         "                                          frame; DIR gets recognition.png\n"
         "  name WORD [--object ID | --egomap ID] [--move | --correct]\n"
         "                                          hear WORD for what the robot fixates (or\n"
         "                                          the object, or person; thesis 10.2): three\n"
         "                                          namings make it firm; --move takes it from\n"
         "                                          what it named, --correct too, firm at once\n"
         "  name WORD --forget                      forget the word\n"
         "  words [ID]                              the words, of one object (or person) or all\n"
         "  events [--kind K,K] [--object ID] [--after N --incarnation I] [--count N]\n"
         "                                          the one result stream: segmentation,\n"
         "                                          recognition, egomap, naming, gaze,\n"
         "                                          headpose; each numbered, resumable after N\n"
         "  call METHOD [JSON]                      any unary method by name (gaze.v1.Gaze's,\n"
         "                                          or SERVICE/METHOD), as the server describes\n"
         "                                          it by reflection; request and reply as JSON\n"
         "  find WORD                               turn to what WORD names, search for it\n"
         "                                          there and around, fixate it (30 s, or\n"
         "                                          --timeout if longer)\n"
         "\n"
         "exit codes: 0 ok; 1 gazed unreachable, failing, or not done within --timeout;\n"
         "            2 bad command line\n";
}

}  // namespace gazectl
