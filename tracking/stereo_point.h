#pragma once

#include <optional>
#include <string>

#include <Eigen/Geometry>
#include <opencv2/core/mat.hpp>

#include "tracking/gaze_geometry.h"
#include "tracking/head_geometry.h"

namespace gazed::tracking {

struct StereoPointOptions {
  /// The matched patch is 2 half_px + 1 square, [3, 40]; twice or three times that if it
  /// has too little contrast.
  int half_px = 10;
  int grow_steps = 3;           ///< the patch may grow to this many times half_px, [1, 5]
  int across_px = 4;            ///< search this far either side of the epipolar line, [0, 20]
  double near_m = 0.25, far_m = 1.6;  ///< along the left eye's ray, 0 < near < far
  double min_correlation = 0.8;  ///< normalised correlation of an accepted match, (0, 1]
  double min_contrast = 4.0;     ///< grey-level standard deviation of a patch worth matching, >= 0
  /// The match must beat every other along the line more than a half patch away by this
  /// much of correlation, [0, 1]: else it is ambiguous.
  double min_uniqueness = 0.05;

  /// True if every field is in range; else false naming each offending field.
  bool IsValid(std::string* error) const;
};

struct StereoPoint {
  Eigen::Vector3d p_Torso;   ///< the point, torso frame, m
  Eigen::Vector2d right_uv;  ///< where the right eye sees it, px
  double correlation = 0;
  Eigen::Vector2d matched_uv;  ///< the left-eye pixel whose patch was matched (StereoPointNear: maybe not uv)
};

/// Where StereoPointNear looks when the point itself cannot be matched.
struct StereoNearOptions {
  int ring_px = 10;   ///< rings of points this far apart around the pixel, [2, 100]
  int reach_px = 80;  ///< out to this far, [ring_px, 400]
  int directions = 16;  ///< points per ring, [4, 64]
  /// A point counts only if this share of its patch has the colour at the pixel (within
  /// colour_distance): it is on the edge of the same thing, not on what lies beside it. [0, 1]
  double min_same_colour = 0.2;
  double colour_distance = 30;  ///< RGB distance, > 0

  bool IsValid(std::string* error) const;
};

/// Where the point seen at the left eye's pixel `uv` is: the patch around it matched along
/// the right eye's epipolar band (the left ray's points from near_m to far_m, seen by the
/// right eye), then both rays triangulated. Eye poses come from the head's own geometry
/// and joint angles `q` at the frames' moment. nullopt, with the reason in `why` (if not
/// null), for a featureless patch, no good match, an ambiguous one (as good a match
/// elsewhere on the line), or a point off the near-far range.
/// Frames are CV_8UC3 of `camera`'s size. @throws std::invalid_argument for bad options.
std::optional<StereoPoint> StereoPointAt(const Pinhole& camera, const HeadGeometry& geometry, const JointAngles& q,
                                         const cv::Mat& left_rgb, const cv::Mat& right_rgb, const Eigen::Vector2d& uv,
                                         const StereoPointOptions& options, std::string* why = nullptr);

/// StereoPointAt at `uv`, or where that finds the patch featureless or its match
/// ambiguous (the plain face of an object), at the nearest points on rings round it whose
/// patches take in the colour at `uv`: the median depth of the first ring with a match,
/// put on `uv`'s own ray. So a poke at a plain face strikes the thing there, at the depth
/// of its edges. nullopt with the reasons in `why` if no ring out to reach_px has one.
/// @throws std::invalid_argument for bad options.
std::optional<StereoPoint> StereoPointNear(const Pinhole& camera, const HeadGeometry& geometry, const JointAngles& q,
                                           const cv::Mat& left_rgb, const cv::Mat& right_rgb, const Eigen::Vector2d& uv,
                                           const StereoPointOptions& options, const StereoNearOptions& near,
                                           std::string* why = nullptr);

}  // namespace gazed::tracking
