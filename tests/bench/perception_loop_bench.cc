// Per-frame cost of the perception loop (attention + tracker + stereo + gaze control) on
// 320x240 eye images from the simulated robot, one core. Frames are rendered first; only
// the loop is timed. Run by hand: build/tests/bench/perception_loop_bench
#include <benchmark/benchmark.h>

#include "tests/tracking/closed_loop.h"

namespace gazed::tracking {
namespace {

// Frames of the robot following attention around the table, rendered once.
const std::vector<StereoFrame>& Frames() {
  static const std::vector<StereoFrame> frames = [] {
    JointAngles start{};
    At(start, Joint::kNeckTilt) = 0.5;
    At(start, Joint::kEyeTilt) = 0.2;
    ClosedLoop sim(GazeLoop::Options{}, start);
    std::vector<StereoFrame> out;
    for (int i = 0; i < 90; ++i) {
      out.push_back(sim.Frame());
      sim.Run(1.0 / 30);
    }
    return out;
  }();
  return frames;
}

void BM_PerceptionLoop(benchmark::State& state, bool faces) {
  const std::vector<StereoFrame>& frames = Frames();
  GazeLoop::Options options;
  GazeLink link;
  GazeControl control(options.controller, frames.front().head, &link);
  GazeLoop loop(options, frames.front().head, nullptr, &link);
  AttentionWeights weights;
  if (!faces) weights.face = 0;
  loop.attention().set_weights(weights);
  size_t i = 0;
  for (auto _ : state) {
    const StereoFrame& frame = frames[i++ % frames.size()];
    benchmark::DoNotOptimize(loop.OnFrame(frame));
    HeadState tick = frame.head;
    for (int s = 0; s < ClosedLoop::kStepsPerFrame; ++s) {  // the control ticks until the next frame
      tick.time_s += 0.001;
      benchmark::DoNotOptimize(control.Tick(tick));
    }
  }
  state.SetLabel(faces ? "with the face detector" : "without the face detector");
}
BENCHMARK_CAPTURE(BM_PerceptionLoop, with_faces, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PerceptionLoop, without_faces, false)->Unit(benchmark::kMillisecond);

void BM_Attention(benchmark::State& state) {
  const std::vector<StereoFrame>& frames = Frames();
  Attention attention(AttentionOptions{});
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(attention.Update(frames[i++ % frames.size()].left_rgb, Eigen::Matrix3d::Identity(),
                                              Eigen::Isometry3d::Identity(), 1.0 / 30));
  }
}
BENCHMARK(BM_Attention)->Unit(benchmark::kMillisecond);

void BM_Tracker(benchmark::State& state) {
  const std::vector<StereoFrame>& frames = Frames();
  Tracker tracker;
  tracker.Commit(frames.front().left_rgb, {160, 120}, TargetSource::kRequest);
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(tracker.Update(frames[i++ % frames.size()].left_rgb, {0, 0}));
    if (tracker.state() != TrackerState::kTracking) tracker.Commit(frames[i % frames.size()].left_rgb, {160, 120}, TargetSource::kRequest);
  }
}
BENCHMARK(BM_Tracker)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace gazed::tracking

BENCHMARK_MAIN();
