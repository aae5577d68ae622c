#pragma once

#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "headpose/similarity.h"

namespace gazed::headpose {

/// Tuning of the mesh of template trackers laid over the head (thesis 8.7.1, figure 8-18).
struct TrackerMeshOptions {
  int spacing_px = 7;           ///< grid spacing of the mesh, px, > 0
  int patch_px = 9;             ///< side of each tracker's template, px, >= 3
  double min_texture = 2e-4;    ///< cv::cornerMinEigenVal (block patch_px, aperture 3) to place a node, >= 0
  double max_match_error = 14;  ///< mean abs grey difference of a poor correlation, > 0
  double residual_px = 1.2;     ///< allowed departure from the mesh's similarity motion, >= 0 ...
  double residual_fraction = 0.35;  ///< ... plus this fraction of the node's own motion, >= 0
  int max_strikes = 2;          ///< consecutive inconsistent frames before a node is destroyed, > 0
  double outline_margin = 0.92; ///< nodes must stay inside this fraction of the outline, (0, 1]

  /// True if every field is in range; else false naming each offending field, its value
  /// and its range in `error` (if not null).
  bool IsValid(std::string* error) const;
};

/// One template tracker of the mesh.
struct MeshNode {
  cv::Point2f p;          ///< current image position, px
  cv::Point2f prev;       ///< position in the previous frame
  bool has_surface = false;
  cv::Point2d s;          ///< surface coordinate, valid when has_surface
  int age = 0;            ///< frames tracked
  int strikes = 0;        ///< consecutive inconsistent frames
};

/// Nodes are pyramidal Lucas-Kanade patch trackers (matching each template in the next
/// frame); they are destroyed when they misbehave (lost, poor correlation, inconsistent
/// with the mesh's similarity motion, or off the head outline) and recreated on empty,
/// textured parts of the head. Not thread-safe.
class TrackerMesh {
 public:
  /// @throws std::invalid_argument if !options.IsValid().
  explicit TrackerMesh(const TrackerMeshOptions& options);

  /// Adds nodes on the empty, textured cells of a grid over `outline`'s interior.
  void Populate(const cv::Mat& gray, const cv::RotatedRect& outline);
  /// Tracks every node from `prev` to `cur` (CV_8UC1) and returns the mesh's robust
  /// similarity motion, or nullopt (and no nodes) with too few nodes to fit one.
  std::optional<Similarity> Track(const cv::Mat& prev, const cv::Mat& cur);
  /// Destroys nodes that have left `outline`.
  void Prune(const cv::RotatedRect& outline);
  void Clear() { nodes_.clear(); }

  std::vector<MeshNode>& nodes() { return nodes_; }
  const std::vector<MeshNode>& nodes() const { return nodes_; }

 private:
  TrackerMeshOptions options_;
  std::vector<MeshNode> nodes_;
};

}  // namespace gazed::headpose
