// gazectl: the command-line client of gazed. See `gazectl --help`.
#include <cstdio>
#include <iostream>

#include "gazectl_args.h"
#include "verbs.h"

int main(int argc, char** argv) {
  try {
    const gazectl::Args args =
        gazectl::ParseArgs(std::vector<std::string>(argv + 1, argv + argc));
    if (args.verb == "help") {
      std::cout << gazectl::Usage();
      return 0;
    }
    if (args.verb == "status") return gazectl::RunStatus(args);
    if (args.verb == "health") return gazectl::RunHealth(args);
    if (args.verb == "sim") return gazectl::RunSim(args);
    if (args.verb == "watch" && !args.rest.empty() && args.rest[0] == "gaze") return gazectl::RunWatchGaze(args);
    if (args.verb == "watch") return gazectl::RunWatchFrames(args);
    if (args.verb == "look") return gazectl::RunLook(args);
    if (args.verb == "egomap") return gazectl::RunEgomap(args);
    if (args.verb == "gaze") return gazectl::RunGaze(args);
    if (args.verb == "headpose") return gazectl::RunHeadPose(args);
    throw gazectl::UsageError("unknown verb '" + args.verb + "'");
  } catch (const gazectl::UsageError& error) {
    std::fprintf(stderr, "gazectl: %s (see gazectl --help)\n", error.what());
    return 2;
  } catch (const std::exception& error) {
    std::fprintf(stderr, "gazectl: %s\n", error.what());
    return 1;
  }
}
