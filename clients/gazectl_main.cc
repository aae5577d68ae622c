// gazectl: the command-line client of gazed. See `gazectl --help`.
#include "clients/gazectl_args.h"
#include "clients/verbs.h"

namespace {

int RunVerb(const gazectl::Args& args) {
  if (args.verb == "status") return gazectl::RunStatus(args);
  if (args.verb == "health") return gazectl::RunHealth(args);
  if (args.verb == "sim") return gazectl::RunSim(args);
  if (args.verb == "watch" && !args.rest.empty() && args.rest[0] == "gaze") return gazectl::RunWatchGaze(args);
  if (args.verb == "watch") return gazectl::RunWatchFrames(args);
  if (args.verb == "look") return gazectl::RunLook(args);
  if (args.verb == "egomap") return gazectl::RunEgomap(args);
  if (args.verb == "gaze") return gazectl::RunGaze(args);
  if (args.verb == "headpose") return gazectl::RunHeadPose(args);
  if (args.verb == "snapshot") return gazectl::RunSnapshot(args);
  if (args.verb == "poke") return gazectl::RunPoke(args);
  if (args.verb == "pokes") return gazectl::RunPokes(args);
  if (args.verb == "objects") return gazectl::RunObjects(args);
  if (args.verb == "object") return gazectl::RunObject(args);
  if (args.verb == "recognise") return gazectl::RunRecognise(args);
  if (args.verb == "name") return gazectl::RunName(args);
  if (args.verb == "words") return gazectl::RunWords(args);
  if (args.verb == "find") return gazectl::RunFind(args);
  if (args.verb == "events") return gazectl::RunEvents(args);
  if (args.verb == "call") return gazectl::RunCall(args);
  throw gazectl::UsageError("unknown verb '" + args.verb + "'");
}

}  // namespace

int main(int argc, char** argv) {
  return gazed::tools::RunTool(
      "gazectl", gazectl::Usage(), argc, argv, gazectl::kGlobalOptions, {},
      [](const gazed::tools::Flags& flags) { return RunVerb(gazectl::ParseArgs(flags)); },
      gazed::tools::Flags::Positional::kStop);
}
