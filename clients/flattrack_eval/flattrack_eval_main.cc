// flattrack-eval: runs flat-track and the landmark baseline over a head-pose dataset
// directory (the BU layout, real or from bu-generate), prints a per-sequence and overall
// table, writes CSVs and PNG plots. See `flattrack-eval --help`.
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include <opencv2/imgcodecs.hpp>

#include "clients/flattrack_eval/evaluation_report.h"
#include "clients/flattrack_eval/video_hold.h"
#include "clients/tools/flags.h"

namespace {

constexpr const char* kUsage = R"(usage: flattrack-eval --data DIR [options]
       flattrack-eval --video FILE [--frames N] [--out DIR]

Runs flat-track, the landmark baseline (dlib 68 landmarks + solvePnP) and the two fused
on every NAME.avi with a NAME.dat in DIR. Errors are per axis, in degrees, after re-basing estimate and truth
to their first frame (as the published BU results are); every frame counts, a lost tracker
holding its last pose. Speeds are frames per second of wall time in each tracker's Track(),
one thread, measured in the same run.

  --data DIR         the dataset directory
  --out DIR          CSVs and PNGs go here (created if missing; default
                     $XDG_CACHE_HOME/gazed/flattrack-eval, else ~/.cache/gazed/flattrack-eval)
  --sequences A,B    only these sequences (default all)
  --loop N           the thesis' stability test: each sequence played forward and back N
                     times as one run (default 1: played once, forward)
  --no-reinit        flat-track initialises on its first frontal detection only
  --focal PX         camera focal length, pixels (default 343.1: 320 px across 50 deg,
                     what bu-generate renders)
  --trackers LIST    flat-track,landmarks,fused (default all three; fused: the two in one
                     filter, headpose/fused/)

With --video, flat-track plays a video with no ground truth (e.g. franck.mp4, the FG-net
talking face: scripts/fetch-faces.sh fetches it) scaled to 320 px wide, and reports how
long it holds the face, how often it re-initialises, and how often it is on the face an
independent Viola-Jones detector finds. The landmark baseline runs beside it on the same
frames: their agreement per axis (both re-based to the first frame both have a pose)
stands in for the truth, and both are plotted; --frames N stops after N frames.
)";

// Out of the working tree: $XDG_CACHE_HOME/gazed/flattrack-eval, else under ~/.cache.
std::string DefaultOutDir() {
  if (const char* cache = std::getenv("XDG_CACHE_HOME"); cache != nullptr && *cache != '\0')
    return std::string(cache) + "/gazed/flattrack-eval";
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0')
    return std::string(home) + "/.cache/gazed/flattrack-eval";
  return (std::filesystem::temp_directory_path() / "gazed-flattrack-eval").string();
}

int Run(const gazed::tools::Flags& flags) {
  using namespace gazed;
  const std::string out_dir = flags.String("out", DefaultOutDir());
  if (flags.Has("video")) {
    flattrack_eval::VideoHoldOptions video;
    video.video_path = flags.String("video", "");
    video.out_dir = out_dir;
    video.max_frames = flags.Int("frames", 0, 0, 10'000'000);
    std::filesystem::create_directories(video.out_dir);
    headpose::FlatTrackOptions params;
    params.focal_px = flags.Double("focal", params.focal_px, 1, 100000);
    flattrack_eval::RunVideoHold(video, params, std::cout);
    std::cout << "flattrack-eval: PNGs in " << out_dir << "\n";
    return 0;
  }
  if (!flags.Has("data")) throw tools::UsageError("--data DIR (or --video FILE) is required");
  flattrack_eval::EvaluationOptions options;
  options.data_dir = flags.String("data", "");
  options.out_dir = out_dir;
  options.sequences = flags.List("sequences", {});
  options.loop_iterations = flags.Int("loop", 1, 1, 1000);
  options.reinitialise = !flags.Has("no-reinit");
  options.focal_px = flags.Double("focal", 343.1, 1, 100000);
  for (const std::string& tracker : flags.List("trackers", {"flat-track", "landmarks", "fused"})) {
    if (tracker == "flat-track") options.run_flat_track = true;
    else if (tracker == "landmarks") options.run_landmarks = true;
    else if (tracker == "fused") options.run_fused = true;
    else throw tools::UsageError("unknown tracker '" + tracker + "' (flat-track, landmarks, fused)");
  }
  const int exit_code = flattrack_eval::RunEvaluation(options, std::cout);
  std::cout << "flattrack-eval: CSVs and PNGs in " << out_dir << "\n";
  return exit_code;
}

}  // namespace

int main(int argc, char** argv) {
  return gazed::tools::RunTool("flattrack-eval", kUsage, argc, argv,
                               {"data", "video", "frames", "out", "sequences", "loop", "focal", "trackers"},
                               {"no-reinit"}, Run);
}
