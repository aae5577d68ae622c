#include "clients/poke_views/view_set.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <tuple>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

namespace gazed::poke_views {

std::vector<View> ReadViews(const std::string& dir) {
  if (!std::filesystem::is_directory(dir)) throw std::runtime_error("no views directory '" + dir + "'");
  const std::string suffix = "_rgb.png";
  std::vector<View> views;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    const std::string name = entry.path().filename().string();
    if (name.size() <= suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    const std::string stem = name.substr(0, name.size() - suffix.size());
    const size_t first = stem.find('_'), second = stem.find('_', first + 1);
    const std::string seed = first == std::string::npos ? "" : stem.substr(first + 1, second - first - 1);
    if (second == std::string::npos || seed.empty() || seed.find_first_not_of("0123456789") != std::string::npos) {
      throw std::runtime_error("'" + name + "' is not named SCENE_SEED_OBJECT_rgb.png");
    }
    View view;
    view.scene = stem.substr(0, first);
    view.seed = static_cast<uint32_t>(std::stoul(seed));
    view.object = stem.substr(second + 1);
    const cv::Mat bgr = cv::imread(entry.path().string(), cv::IMREAD_COLOR);
    const std::string mask_path = dir + "/" + stem + "_mask.png";
    view.mask = cv::imread(mask_path, cv::IMREAD_GRAYSCALE);
    if (bgr.empty()) throw std::runtime_error("cannot read '" + entry.path().string() + "'");
    if (view.mask.empty()) throw std::runtime_error("cannot read '" + mask_path + "', the mask of '" + name + "'");
    if (view.mask.size() != bgr.size()) throw std::runtime_error("'" + mask_path + "' is not the size of its view");
    cv::cvtColor(bgr, view.rgb, cv::COLOR_BGR2RGB);
    views.push_back(std::move(view));
  }
  if (views.empty()) throw std::runtime_error("no views (SCENE_SEED_OBJECT_rgb.png) in '" + dir + "'");
  std::sort(views.begin(), views.end(), [](const View& a, const View& b) { return std::tie(a.seed, a.scene) < std::tie(b.seed, b.scene); });
  return views;
}

ViewSplit SplitViews(const std::vector<View>& views) {
  ViewSplit split;
  std::map<std::string, int> seen;  // per object: the scenes cycle through the objects
  for (const View& v : views) (seen[v.object]++ % 2 == 0 ? split.taught : split.held_out).push_back(&v);
  return split;
}

}  // namespace gazed::poke_views
