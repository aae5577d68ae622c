#pragma once

#include <array>
#include <cstdint>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "recognition/oriented_regions.h"

namespace gazed::recognition {

/// What a pair of oriented regions looks like, invariant to translation, scale and
/// in-plane rotation (thesis 5.2, figure 5-2): the angle between them and where the second
/// lies from the first against the first's orientation (which together place their
/// projected intersection for the distance between them), and the colours at the quarter
/// points of the line between their centres. Packed into one hash key. Not the regions'
/// lengths: region growing breaks an edge in different places in different views.
using PairKey = uint32_t;

/// The colour of a pixel with luminance normalised away (thesis 5.2): one of six hues, or
/// 0 for a grey too unsaturated or dark to have one. `rgb` CV_8UC3.
int ColourClass(const cv::Mat& rgb, cv::Point at);

/// A pair's keys: one, or up to 32 when learning (KeysOf's `near_edges`).
struct PairKeys {
  std::array<PairKey, 32> key;  // only the first `count` are set
  int count = 0;
  const PairKey* begin() const { return key.data(); }
  const PairKey* end() const { return key.data() + count; }
  bool empty() const { return count == 0; }
};

/// The pair (first, second) in `rgb` (CV_8UC3, the image the regions were grown in):
/// its key, or none if a quarter point is outside the image or the centres coincide.
/// With `near_edges`, also the keys a slightly other view of the pair would have, which a
/// view to learn from enters too: the neighbouring angle bin of an angle within a quarter
/// bin of it, and the neighbouring colour of a quarter point whose hue is within 5 degrees
/// of their boundary (up to 32 keys). No allocation: matching calls it for every pair.
PairKeys KeysOf(const OrientedRegion& first, const OrientedRegion& second, const cv::Mat& rgb, bool near_edges = false);

/// The quarter points of the line from `first`'s centre to `second`'s, where the pair's
/// colours are sampled.
std::array<cv::Point, 3> QuarterPoints(const OrientedRegion& first, const OrientedRegion& second);

}  // namespace gazed::recognition
