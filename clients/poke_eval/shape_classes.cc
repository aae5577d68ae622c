#include "clients/poke_eval/shape_classes.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>

namespace gazed::poke_eval {
namespace {

struct Spread {
  double mean = 0, sd = 0;
};

template <class Get>
Spread SpreadOf(const std::vector<ShapeSample>& samples, Get get) {
  Spread s;
  for (const ShapeSample& x : samples) s.mean += get(x) / static_cast<double>(samples.size());
  for (const ShapeSample& x : samples) s.sd += std::pow(get(x) - s.mean, 2) / static_cast<double>(samples.size());
  s.sd = std::sqrt(s.sd);
  return s;
}

double Area(const ShapeSample& s) { return s.area_px; }
double Hu2(const ShapeSample& s) { return s.hu2; }

}  // namespace

double LeaveOneOutAccuracy(const std::vector<ShapeSample>& samples) {
  if (samples.size() < 2) return 0;
  const double area_sd = std::max(SpreadOf(samples, Area).sd, 1e-9), hu_sd = std::max(SpreadOf(samples, Hu2).sd, 1e-12);
  int right = 0;
  for (size_t i = 0; i < samples.size(); ++i) {
    double best = std::numeric_limits<double>::infinity();
    size_t nearest = i;
    for (size_t j = 0; j < samples.size(); ++j) {
      if (j == i) continue;
      const double d = std::hypot((samples[i].area_px - samples[j].area_px) / area_sd, (samples[i].hu2 - samples[j].hu2) / hu_sd);
      if (d < best) best = d, nearest = j;
    }
    right += samples[nearest].label == samples[i].label;
  }
  return static_cast<double>(right) / static_cast<double>(samples.size());
}

void PrintShapeClasses(const std::vector<ShapeSample>& samples) {
  std::map<std::string, std::vector<ShapeSample>> by_label;
  for (const ShapeSample& s : samples) by_label[s.label].push_back(s);
  std::printf("\nfigure 3-13: area and second Hu moment of each object's masks\n");
  std::printf("%-22s %5s %16s %22s\n", "object", "masks", "area px (sd)", "hu2 (sd)");
  for (const auto& [label, group] : by_label) {
    const Spread area = SpreadOf(group, Area), hu = SpreadOf(group, Hu2);
    std::printf("%-22s %5zu %8.0f (%5.0f) %12.5f (%7.5f)\n", label.c_str(), group.size(), area.mean, area.sd, hu.mean, hu.sd);
  }
  std::printf("leave-one-out nearest neighbour on (area, hu2): %.1f%% of %zu masks, %zu objects (chance %.0f%%)\n",
              100 * LeaveOneOutAccuracy(samples), samples.size(), by_label.size(),
              by_label.empty() ? 0.0 : 100.0 / static_cast<double>(by_label.size()));
}

}  // namespace gazed::poke_eval
