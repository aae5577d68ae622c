// Speed of the landmark baseline on one core at 320x240: Track() on a frame cut from the
// Grace Hopper photograph (Debian python-matplotlib-data), face about 125 px wide, in
// detection mode (the HOG detector on the whole frame, then landmarks and pose) and in
// tracking mode (landmarks in the box from the previous frame, and pose). The fps
// counter is frames per second of CPU time, which holds on a shared machine; one thread.
//
//   landmark_baseline_bench [--benchmark_repetitions=N ...]
#include <stdexcept>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "headpose/baseline/landmark_baseline.h"

namespace {

using gazed::headpose::LandmarkBaseline;
using gazed::headpose::LandmarkBaselineOptions;

const cv::Mat& Frame() {
  static const cv::Mat frame = [] {
    const cv::Mat photo = cv::imread("/usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg", cv::IMREAD_COLOR);
    if (photo.empty()) throw std::runtime_error("grace_hopper.jpg not found (install python-matplotlib-data)");
    cv::Mat f, rgb;
    cv::resize(photo(cv::Rect(0, 20, 512, 384)), f, cv::Size(320, 240), 0, 0, cv::INTER_AREA);
    cv::cvtColor(f, rgb, cv::COLOR_BGR2RGB);  // the trackers take RGB
    return rgb;
  }();
  return frame;
}

void Report(benchmark::State& state, int frames, int found) {
  state.counters["fps"] = benchmark::Counter(frames, benchmark::Counter::kIsRate);
  state.counters["found"] = static_cast<double>(found) / frames;
}

void BM_TrackDetecting(benchmark::State& state) {
  LandmarkBaselineOptions params;
  params.detect_upsample = static_cast<int>(state.range(0));
  LandmarkBaseline baseline(params);
  int frames = 0;
  int found = 0;
  for (auto _ : state) {
    baseline.Reset();  // every frame acquires the face afresh
    found += baseline.Track(Frame()).detected;
    ++frames;
  }
  Report(state, frames, found);
}
BENCHMARK(BM_TrackDetecting)->ArgName("upsample")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_TrackTracking(benchmark::State& state) {
  LandmarkBaselineOptions params;
  params.redetect_every = 0;
  LandmarkBaseline baseline(params);
  if (!baseline.Track(Frame()).found) throw std::runtime_error("no face in the benchmark frame");
  int frames = 0;
  int found = 0;
  for (auto _ : state) {
    const auto pose = baseline.Track(Frame());
    found += pose.found && !pose.detected;
    ++frames;
  }
  Report(state, frames, found);
}
BENCHMARK(BM_TrackTracking)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  cv::setNumThreads(1);  // one core, as the thesis' figures
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
