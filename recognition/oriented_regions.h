#pragma once

#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "recognition/orientation_map.h"

namespace gazed::recognition {

struct OrientedRegionOptions {
  /// A pixel joins a region when its orientation is within this of the region's mean so
  /// far, degrees, (0, 90]: a curve breaks into short straight pieces.
  double max_angle_deg = 20;
  int min_area_px = 8;       ///< smaller regions are dropped, >= 1
  /// At most this many regions a frame before long ones are cut, >= 1: past it the size
  /// threshold rises, so the cost of what uses the regions stays bounded however busy the
  /// scene (thesis 5.2).
  int max_regions = 150;
  /// Completion (thesis 5.12): two regions within complete_angle_deg of each other, each
  /// centre within complete_offset_px of the other's line, whose ends are less than
  /// complete_gap_px apart along it (or which lie side by side), are one edge that region
  /// growing broke, or an occluder hid part of: they are joined. 0: none are. All >= 0.
  /// Chosen on the ten-object scene's dev views: recognition error 13.0 -> 9.3%, half
  /// occluded 66.7 -> 35.2% (end to end only: 13.0%, 40.7%).
  double complete_gap_px = 10;
  double complete_angle_deg = 10;
  double complete_offset_px = 4;
  /// A region longer than this is cut into equal pieces no longer (after completion and the
  /// size threshold), so a plain object of a few long edges (a bottle: two sides and an
  /// end) has pairs enough to be known by. 0: none are cut. >= 0. Chosen on the
  /// eleven-object scene's dev views: recognition error 14.8% uncut, 5.6% at 15, 0% at 20,
  /// 1.9% at 25, 7.4% at 30.
  double max_length_px = 20;

  /// True if every field is in range; else false naming each offending field.
  bool IsValid(std::string* error) const;
};

/// A set of contiguous pixels of coherent orientation: an edge, a line, a piece of a curve.
struct OrientedRegion {
  cv::Point2f centre;    ///< image pixels, the mean of its pixels
  double angle_rad = 0;  ///< the mean orientation (double angles), [0, pi), image axes
  double length_px = 0;  ///< its extent along angle_rad
  int area_px = 0;
  cv::Rect box;
};

struct OrientedRegions {
  std::vector<OrientedRegion> regions;  ///< largest first
  /// CV_32SC1, image size: i + 1 on regions[i]'s pixels, 0 elsewhere.
  cv::Mat labels;
  int min_area_px = 0;  ///< the size threshold used, after raising it for max_regions
};

/// Grows regions of coherent orientation over an orientation map (the pixels with
/// strength > 0, 8-connected), largest first and at most max_regions of them.
/// @throws std::invalid_argument for bad options or a map whose planes are not CV_32FC1
/// of one size.
OrientedRegions GrowOrientedRegions(const OrientationMap& map, const OrientedRegionOptions& options = {});

}  // namespace gazed::recognition
