#include "recognition/view_clusters.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <stdexcept>
#include <tuple>

#include "common/option_checks.h"

namespace gazed::recognition {

bool ViewClusterOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.InRange("neighbours", neighbours, 1, 10);
  check.InRange("min_similarity", min_similarity, 0.0, 1.0);
  return check.Done(error);
}

std::vector<int> ClusterViews(const std::vector<cv::Mat>& views, const ViewClusterOptions& options) {
  if (std::string why; !options.IsValid(&why)) throw std::invalid_argument("ViewClusterOptions: " + why);
  const size_t n = views.size();
  std::vector<size_t> parent(n);
  std::iota(parent.begin(), parent.end(), size_t{0});
  const auto root = [&](size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (size_t i = 0; i < n; ++i) {
    std::vector<std::pair<double, size_t>> alike;  // (-similarity, view): most alike first
    for (size_t j = 0; j < n; ++j) {
      if (j != i) alike.emplace_back(-ColourSimilarity(views[i], views[j]), j);
    }
    const size_t k = std::min(alike.size(), static_cast<size_t>(options.neighbours));
    std::partial_sort(alike.begin(), alike.begin() + static_cast<long>(k), alike.end());
    for (size_t m = 0; m < k && -alike[m].first >= options.min_similarity; ++m) parent[root(i)] = root(alike[m].second);
  }
  std::map<size_t, int> label;
  std::vector<int> labels(n);
  for (size_t i = 0; i < n; ++i) labels[i] = label.emplace(root(i), static_cast<int>(label.size())).first->second;
  return labels;
}

std::vector<int> StableIds(const std::vector<int>& groups, const std::vector<int>& previous, int next_id) {
  if (groups.size() != previous.size()) throw std::invalid_argument("StableIds: a group and a previous id for each view");
  std::map<std::pair<int, int>, int> overlap;  // (group, previous id) -> views
  for (size_t i = 0; i < groups.size(); ++i) {
    if (previous[i] >= 0) ++overlap[{groups[i], previous[i]}];
  }
  std::vector<std::tuple<int, int, int>> pairs;  // (-views, group, id): largest first, then by group and id
  for (const auto& [key, views] : overlap) pairs.emplace_back(-views, key.first, key.second);
  std::sort(pairs.begin(), pairs.end());
  std::map<int, int> id_of;  // group -> id
  std::map<int, bool> taken;
  for (const auto& [views, g, id] : pairs) {
    if (id_of.count(g) || taken[id]) continue;
    id_of[g] = id;
    taken[id] = true;
  }
  std::vector<int> ids(groups.size());
  for (size_t i = 0; i < groups.size(); ++i) {
    auto [it, fresh] = id_of.emplace(groups[i], next_id);
    if (fresh) ++next_id;
    ids[i] = it->second;
  }
  return ids;
}

}  // namespace gazed::recognition
