// catalog-eval: the orientation catalog (thesis ch. 4) taught by poked views, scored on
// views it was not taught by.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <set>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "clients/poke_views/view_set.h"
#include "clients/tools/flags.h"
#include "clients/tools/progress_bar.h"
#include "recognition/boundary_samples.h"
#include "recognition/orientation_filter.h"
#include "recognition/steerable_filter.h"

namespace {

constexpr const char* kUsage = R"(usage: catalog-eval --views DIR [--out DIR]

Teaches the orientation catalog (thesis 4.3) with the boundaries of poked views, as the
robot would learn it, and scores it on other views. The views are poke-eval's (--views):
every other view of each object, in seed order, teaches; the rest are held out. Reports the catalog's
coverage as views arrive (thesis: 76% of the 65536 appearances seen after about 500
boundaries, the rest within one bit of a seen one), then on the held-out views the
memory-based filter's and the steerable G2/H2 filter's angles against the held-out masks'
boundary directions, and the two filters' agreement where the steerable one is strong.

  --views DIR   poke-eval --views output: SCENE_SEED_OBJECT_rgb.png and _mask.png
  --out DIR     catalog.bin (the taught catalog) and orientation PNGs, figure 4-9 style:
                view, memory-based filter, steerable filter, hue for angle (default
                ./catalog-eval)
)";

using namespace gazed::recognition;
using gazed::poke_views::View;

constexpr double kDeg = 180 / std::numbers::pi;

double Median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

cv::Mat Grey(const View& view) {
  cv::Mat grey;
  cv::cvtColor(view.rgb, grey, cv::COLOR_RGB2GRAY);
  return grey;
}

// Hue for angle, brightness for strength relative to `full`: figure 4-1's colour code (BGR).
cv::Mat Coloured(const OrientationMap& map, double full) {
  cv::Mat hsv(map.angle.size(), CV_8UC3);
  for (int y = 0; y < hsv.rows; ++y) {
    for (int x = 0; x < hsv.cols; ++x) {
      const double v = std::min(1.0, map.strength.at<float>(y, x) / full);
      hsv.at<cv::Vec3b>(y, x) = {cv::saturate_cast<uint8_t>(map.angle.at<float>(y, x) * kDeg), 255, cv::saturate_cast<uint8_t>(255 * v)};
    }
  }
  cv::Mat bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  return bgr;
}

float StrongLevel(const cv::Mat& strength, double quantile) {
  std::vector<float> s(strength.begin<float>(), strength.end<float>());
  const auto at = s.begin() + static_cast<long>(quantile * static_cast<double>(s.size() - 1));
  std::nth_element(s.begin(), at, s.end());
  return *at;
}

int Run(const gazed::tools::Flags& flags) {
  if (!flags.Has("views")) throw gazed::tools::UsageError("--views DIR is needed (poke-eval --views writes it)");
  const std::vector<View> views = gazed::poke_views::ReadViews(flags.String("views", ""));
  const std::string out = flags.String("out", "catalog-eval");
  std::filesystem::create_directories(out);
  const auto [taught, held_out] = gazed::poke_views::SplitViews(views);

  OrientationCatalog catalog;
  const std::set<size_t> report_at = {10, 25, 50, 100, 200, 400, 800, taught.size()};
  std::printf("%-8s %9s %8s %13s\n", "views", "samples", "seen", "within 1 bit");
  for (size_t i = 0; i < taught.size(); ++i) {
    LearnBoundary(taught[i]->rgb, taught[i]->mask, catalog);
    if (report_at.count(i + 1)) {
      const CatalogCoverage c = catalog.Coverage();
      std::printf("%-8zu %9lld %7.1f%% %12.1f%%\n", i + 1, static_cast<long long>(catalog.samples()), 100.0 * c.seen / kAppearances,
                  100.0 * c.within_one / kAppearances);
    }
  }
  std::ofstream(out + "/catalog.bin", std::ios::binary) << catalog.Serialise();

  const OrientationFilter learned(catalog);
  const SteerableFilter steerable;
  std::vector<double> learned_error, steered_error, agreement;
  int boundary_pixels = 0, learned_found = 0;
  gazed::tools::ProgressBar bar("held out", static_cast<int>(held_out.size()), "views");
  for (size_t i = 0; i < held_out.size(); ++i) {
    const cv::Mat grey = Grey(*held_out[i]);
    const OrientationMap a = learned.Apply(grey), b = steerable.Apply(grey);
    // The held-out mask's boundary directions, at the boundary itself (no side samples).
    BoundarySamplingOptions on_boundary;
    on_boundary.side_px = 0;
    for (const BoundarySample& s : SampleBoundary(grey, held_out[i]->mask, on_boundary)) {
      const cv::Point p = s.at + cv::Point(2, 2);
      ++boundary_pixels;
      steered_error.push_back(OrientationDifference(b.angle.at<float>(p), s.angle_rad) * kDeg);
      if (a.strength.at<float>(p) <= 0) continue;
      ++learned_found;
      learned_error.push_back(OrientationDifference(a.angle.at<float>(p), s.angle_rad) * kDeg);
    }
    const float strong = StrongLevel(b.strength, 0.75);
    for (int y = 0; y < grey.rows; ++y) {
      for (int x = 0; x < grey.cols; ++x) {
        if (a.strength.at<float>(y, x) > 0 && b.strength.at<float>(y, x) >= strong) {
          agreement.push_back(OrientationDifference(a.angle.at<float>(y, x), b.angle.at<float>(y, x)) * kDeg);
        }
      }
    }
    if (i < 4) {
      cv::Mat grey_bgr, strip;
      cv::cvtColor(grey, grey_bgr, cv::COLOR_GRAY2BGR);
      cv::hconcat(std::vector<cv::Mat>{grey_bgr, Coloured(a, 1.0), Coloured(b, StrongLevel(b.strength, 0.99))}, strip);
      const std::string path = out + "/" + held_out[i]->scene + "_" + std::to_string(held_out[i]->seed) + "_orientation.png";
      if (!cv::imwrite(path, strip)) throw std::runtime_error("cannot write '" + path + "'");
    }
    bar.Update(static_cast<int>(i + 1));
  }
  bar.Finish();
  std::printf("held out: %zu views, %d boundary pixels\n", held_out.size(), boundary_pixels);
  std::printf("  memory-based: median %.1f deg from the boundary's direction, on %.1f%% of its pixels\n", Median(learned_error),
              boundary_pixels ? 100.0 * learned_found / boundary_pixels : 0.0);
  std::printf("  steerable:    median %.1f deg, on every pixel\n", Median(steered_error));
  std::printf("  the two agree to a median %.1f deg where the steerable filter is in its strongest quarter\n", Median(agreement));
  std::printf("catalog-eval: catalog.bin and orientation PNGs in %s\n", out.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return gazed::tools::RunTool("catalog-eval", kUsage, argc, argv, {"views", "out"}, {}, Run);
}
