#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace gazed::headpose {

/// Tuning of the parallel region (thesis 8.7.1).
struct ParallelRegionOptions {
  double extent = 0.6;        ///< radius as a fraction of the outline's half-width, (0, 1]
  double min_flow_px = 0.25;  ///< mean rotation flow below this carries no evidence, >= 0
  double smoothing = 0.15;    ///< weight of each frame's flow peak, [0, 1]
  /// Furthest the region goes from the outline centre (outline units), >= 0. 0 by default: the
  /// flow peak is a weighted mean over the mesh, which is densest on the textured face, so
  /// it follows the face as it turns and hides the sliding that measures the turn (on the
  /// generated sequences it cost 1.5 deg of yaw).
  double max_offset = 0;

  /// True if every field is in range; else false naming each offending field, its value
  /// and its range in `error` (if not null).
  bool IsValid(std::string* error) const;
};

/// The part of the head that faces the camera, where image and surface coordinates are
/// related by a similarity. It lies where the flow due to rotation peaks once the
/// translation is taken out by normalising flow relative to the head outline. It is kept
/// as an offset in the outline's own frame (units of its semi-axes), so it moves and
/// scales with the outline.
class ParallelRegion {
 public:
  /// @throws std::invalid_argument if !options.IsValid().
  explicit ParallelRegion(const ParallelRegionOptions& options);

  /// Mesh node positions in the previous and current frames, and the outline in both.
  void Update(const std::vector<cv::Point2f>& prev, const std::vector<cv::Point2f>& cur,
              const cv::RotatedRect& outline_prev, const cv::RotatedRect& outline_cur);
  /// Puts the region at `offset` (outline units) from the outline centre.
  void Reset(cv::Point2d offset = {0, 0}) { offset_ = offset; }

  cv::Point2d offset() const { return offset_; }
  cv::Point2f Centre(const cv::RotatedRect& outline) const;
  double Radius(const cv::RotatedRect& outline) const;
  bool Contains(const cv::RotatedRect& outline, const cv::Point2f& p) const;

 private:
  ParallelRegionOptions options_;
  cv::Point2d offset_{0, 0};
};

}  // namespace gazed::headpose
