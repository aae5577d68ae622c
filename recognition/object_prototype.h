#pragma once

#include <vector>

#include <opencv2/core/mat.hpp>

namespace gazed::recognition {

/// An object's views brought into line and averaged (thesis 5.9, figure 5-11).
struct Prototype {
  cv::Mat average_rgb;   ///< CV_8UC3, the aligned views' mean, black off the objects
  cv::Mat average_mask;  ///< CV_8UC1, the share of views whose mask covers each pixel, 0-255
  size_t best = 0;       ///< the view most like the average: the object's prototype view
};

/// Aligns each view (`rgb` CV_8UC3 and its `mask` CV_8UC1) on a `size` x `size` canvas:
/// its mask centred, turned so its principal axis lies along x, scaled to a common area;
/// then, over a few rounds, each is flipped (about either axis) to agree best with the
/// average of the others. The average is blurry; the view nearest it is the prototype.
/// @throws std::invalid_argument for no views, views of other types or sizes than their
/// masks, or an empty mask.
Prototype PrototypeOf(const std::vector<cv::Mat>& rgb, const std::vector<cv::Mat>& masks, int size = 96);

}  // namespace gazed::recognition
