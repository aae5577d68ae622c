// Recognition's costs on one core at 320x240, on the Grace Hopper photograph (Debian
// python-matplotlib-data), a busy frame: the memory-based orientation filter (thesis 4.3)
// against the steerable G2/H2 filter at the same scale (figure 4-9), and a whole
// recognition (regions, then pair hashing) with ten objects of four views each known. The
// catalog is taught by 300 synthetic poked views; the objects are synthetic too.
// fps is frames per second of CPU time, OpenCV on one thread; the catalog's run also reports how far its angles
// are from the steerable filter's (median, degrees) where both see an orientation and the
// steerable one is in its strongest quarter.
//
//   recognition_bench [--benchmark_repetitions=N ...]
#include <malloc.h>

#include <algorithm>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <benchmark/benchmark.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "recognition/orientation_filter.h"
#include "recognition/pair_hash.h"
#include "recognition/view_regions.h"
#include "recognition/steerable_filter.h"
#include "tests/recognition/synthetic_views.h"

namespace {

using namespace gazed::recognition;

const cv::Mat& Frame() {
  static const cv::Mat frame = [] {
    const cv::Mat photo = cv::imread("/usr/share/matplotlib/mpl-data/sample_data/grace_hopper.jpg", cv::IMREAD_GRAYSCALE);
    if (photo.empty()) throw std::runtime_error("grace_hopper.jpg not found (install python-matplotlib-data)");
    cv::Mat f;
    cv::resize(photo(cv::Rect(0, 20, 512, 384)), f, cv::Size(320, 240), 0, 0, cv::INTER_AREA);
    return f;
  }();
  return frame;
}

const OrientationCatalog& Catalog() {
  static const OrientationCatalog catalog = testing::TaughtCatalog(300);
  return catalog;
}

double MedianDifferenceDeg(const OrientationMap& learned, const OrientationMap& steered) {
  std::vector<float> strengths(steered.strength.begin<float>(), steered.strength.end<float>());
  std::nth_element(strengths.begin(), strengths.begin() + 3 * strengths.size() / 4, strengths.end());
  const float strong = strengths[3 * strengths.size() / 4];
  std::vector<double> differences;
  for (int y = 0; y < learned.angle.rows; ++y) {
    for (int x = 0; x < learned.angle.cols; ++x) {
      if (learned.strength.at<float>(y, x) > 0 && steered.strength.at<float>(y, x) >= strong) {
        differences.push_back(OrientationDifference(learned.angle.at<float>(y, x), steered.angle.at<float>(y, x)));
      }
    }
  }
  std::nth_element(differences.begin(), differences.begin() + differences.size() / 2, differences.end());
  return differences.empty() ? 90 : differences[differences.size() / 2] * 180 / std::numbers::pi;
}

void BM_CatalogFilter(benchmark::State& state) {
  const OrientationFilter filter(Catalog());
  OrientationMap map;
  for (auto _ : state) benchmark::DoNotOptimize(map = filter.Apply(Frame()));
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["oriented"] = static_cast<double>(cv::countNonZero(map.strength)) / Frame().total();
  state.counters["vs_steerable_deg"] = MedianDifferenceDeg(map, SteerableFilter().Apply(Frame()));
}
BENCHMARK(BM_CatalogFilter)->Unit(benchmark::kMillisecond);

void BM_SteerableFilter(benchmark::State& state) {
  const SteerableFilter filter;
  for (auto _ : state) benchmark::DoNotOptimize(filter.Apply(Frame()));
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SteerableFilter)->Unit(benchmark::kMillisecond);

void BM_Recognise(benchmark::State& state) {
  const OrientationFilter filter(Catalog());
  PairHash hash;
  cv::RNG rng(3);
  for (int object = 0; object < 10; ++object) {
    const cv::Scalar colour(rng.uniform(30, 230), rng.uniform(30, 230), rng.uniform(30, 230));
    for (int view = 0; view < 4; ++view) {
      const testing::SyntheticView shape = testing::RenderView(rng, {320, 240});
      cv::Mat rgb;
      cv::cvtColor(shape.grey, rgb, cv::COLOR_GRAY2RGB);
      rgb.setTo(colour, shape.mask);
      hash.AddView(object, RegionsOf(rgb, filter), rgb, shape.mask);
    }
  }
  cv::Mat rgb;
  cv::cvtColor(Frame(), rgb, cv::COLOR_GRAY2RGB);
  size_t regions = 0;
  for (auto _ : state) {
    const OrientedRegions found = RegionsOf(rgb, filter);
    regions = found.regions.size();
    benchmark::DoNotOptimize(hash.Match(found, rgb));
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["regions"] = static_cast<double>(regions);
  state.counters["entries"] = static_cast<double>(hash.entries());
}
BENCHMARK(BM_Recognise)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  cv::setNumThreads(1);  // one core: OpenCV's own thread pool would share it
  // Large buffers stay in the heap, not mapped and unmapped on every frame: otherwise one
  // benchmark's page faults depend on which ran before it.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
