// The snapshot verb: what the running gazed sees, written as PNG files.
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "clients/grpc_call.h"
#include "clients/out_dir.h"
#include "clients/verbs.h"
#include "gaze/v1/gaze.grpc.pb.h"

namespace gazectl {
namespace {

namespace fs = std::filesystem;


}  // namespace

int RunSnapshot(const Args& args) {
  const SnapshotArgs options = ParseSnapshotArgs(args.rest);
  const std::optional<fs::path> out = MakeOutDir(options.out);
  if (!out) return 1;
  const fs::path& dir = *out;

  const auto channel = Connect(args);
  grpc::ClientContext context;
  SetDeadline(args, &context);
  gaze::v1::Snapshot snapshot;
  const grpc::Status result = gaze::v1::Gaze::NewStub(channel)->GetSnapshot(&context, {}, &snapshot);
  if (!result.ok()) return ReportFailure(args, result, *channel);

  std::string target = "no target";
  if (!snapshot.target().empty() || snapshot.tracker_state() != "idle") {
    target = "target " + (snapshot.target().empty() ? std::string("(no id)") : snapshot.target()) + " (" +
             snapshot.tracker_state() + ")";
    if (snapshot.tracker_state() == "tracking" || snapshot.tracker_state() == "slipping") {
      char at[64];
      std::snprintf(at, sizeof at, " at (%.1f, %.1f) px", snapshot.target_u(), snapshot.target_v());
      target += at;
    }
  }
  std::printf("snapshot of frame %llu at t = %.3f s, %ux%u; %s\n",
              static_cast<unsigned long long>(snapshot.frame_sequence()), snapshot.time_s(), snapshot.width(),
              snapshot.height(), target.c_str());
  const struct {
    const char* name;
    const std::string& png;
    const char* what;
  } files[] = {
      {"left.png", snapshot.left_png(), "left eye"},
      {"right.png", snapshot.right_png(), "right eye"},
      {"attention.png", snapshot.attention_png(), "attention map of the left eye, as a heat map"},
      {"target.png", snapshot.target_png(), "left eye with the tracker's target marked"},
  };
  const int width = static_cast<int>((dir / "attention.png").string().size());  // the longest name
  for (const auto& file : files) {
    const fs::path path = dir / file.name;
    if (file.png.empty()) {
      std::printf("  %-*s  not written: gazed had none for this frame\n", width, path.c_str());
      continue;
    }
    WriteFile(path, file.png);
    std::printf("  %-*s  %s\n", width, path.c_str(), file.what);
  }
  return 0;
}

}  // namespace gazectl
