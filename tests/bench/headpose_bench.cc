// flat-track against the landmark baseline, frames per second on one core at 320x240, in
// one run: both trackers play the same generated BU-layout sequence (the head model
// wearing grace_hopper, 200 frames, bu-generate's defaults), a whole sequence per
// benchmark iteration from a fresh tracker. Counters: fps (frames per CPU second, which
// holds on a shared machine), valid (fraction of frames with a pose).
//
//   headpose_bench [--benchmark_repetitions=N ...]
#include <benchmark/benchmark.h>

#include "clients/bu_generate/sequence_generator.h"
#include "headpose/baseline/landmark_baseline.h"
#include "headpose/flat_track.h"

namespace {

using namespace gazed;

const std::vector<cv::Mat>& Frames() {
  static const std::vector<cv::Mat> frames = [] {
    setenv("MESA_SHADER_CACHE_DIR", GAZED_MESA_SHADER_CACHE_DIR, 1);
    const render::HeadModel model;
    const auto catalogue = render::LoadFaceCatalogue(render::DefaultFaceCatalogue());
    bu_generate::SequenceOptions options;
    options.seed = 5;  // yaw-led
    bu_generate::SequenceRenderer renderer(
        options, model, render::LoadHeadTexture(render::FindFace(catalogue, "grace_hopper", ""), model));
    std::vector<cv::Mat> out;
    for (const auto& pose : bu_generate::MakeTrajectory(options)) out.push_back(renderer.Render(pose));
    return out;
  }();
  return frames;
}

template <typename Tracker, typename Valid>
void Play(benchmark::State& state, const std::function<Tracker()>& make, Valid valid) {
  const std::vector<cv::Mat>& frames = Frames();
  long played = 0, with_pose = 0;
  for (auto _ : state) {
    Tracker tracker = make();
    for (const cv::Mat& frame : frames) with_pose += valid(tracker.Track(frame));
    played += static_cast<long>(frames.size());
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(played), benchmark::Counter::kIsRate);
  state.counters["valid"] = static_cast<double>(with_pose) / static_cast<double>(played);
}

void BM_FlatTrack(benchmark::State& state) {
  Play<headpose::FlatTrack>(
      state, [] { return headpose::FlatTrack(headpose::FlatTrackOptions{}); },
      [](const headpose::HeadPoseEstimate& e) { return e.tracked && e.oriented; });
}

void BM_LandmarkBaseline(benchmark::State& state) {
  Play<headpose::LandmarkBaseline>(
      state,
      [] {
        headpose::LandmarkBaselineOptions params;
        params.focal_px = headpose::FlatTrackOptions{}.focal_px;
        return headpose::LandmarkBaseline(params);
      },
      [](const headpose::LandmarkPose& p) { return p.found; });
}

BENCHMARK(BM_LandmarkBaseline)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FlatTrack)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
