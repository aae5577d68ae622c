#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace gazed::poke_views {

/// One poked view: the contact frame and the active mask poke-eval cut from it.
struct View {
  std::string scene, object;  ///< from the file name: the object's name is for scoring only
  uint32_t seed = 0;
  cv::Mat rgb;   ///< CV_8UC3 RGB
  cv::Mat mask;  ///< CV_8UC1, 255 on the object
};

/// Reads every SCENE_SEED_OBJECT_rgb.png with its _mask.png from `dir` (poke-eval --views),
/// in seed order.
/// @throws std::runtime_error naming the file for a missing directory, an unreadable image,
/// a view without its mask or one of another size, or no views at all.
std::vector<View> ReadViews(const std::string& dir);

/// The thesis' protocol (5.6): every other view of each object, in seed order, teaches;
/// the rest are held out.
struct ViewSplit {
  std::vector<const View*> taught, held_out;
};
ViewSplit SplitViews(const std::vector<View>& views);

}  // namespace gazed::poke_views
