#pragma once

#include <string>
#include <vector>

#include <opencv2/core.hpp>

namespace gazed::headpose {

/// Tuning of eye localisation by optimal paths (thesis 8.7.1, figure 8-16).
struct EyePathsOptions {
  int grid_step = 2;               ///< px between lattice nodes, in the face patch, > 0
  int max_end_rise = 6;            ///< lattice rows the far end point may differ from the near one, >= 0
  /// Eye distance range, fraction of the face width: 0 <= min_separation <= max_separation <= 1.
  double min_separation = 0.3;
  double max_separation = 0.6;
  double max_tilt_deg = 25;        ///< only pairs roughly horizontal are eyes, [0, 90)
  /// Avoided regions smaller than this are noise, larger are not an eye; 0 < min <= max.
  int min_region_cells = 2;
  int max_region_cells = 200;
  double min_contrast = 40;        ///< an eye's darkest cell costs this much more than the paths' mean (cost units), >= 0

  /// True if every field is in range; else false naming each offending field, its value
  /// and its range in `error` (if not null).
  bool IsValid(std::string* error) const;
};

/// Two avoided regions taken to be the eyes, in the coordinates of the cost image.
struct EyePair {
  bool found = false;
  cv::Point2f left;   ///< the eye at smaller x
  cv::Point2f right;
  double contrast = 0;  ///< the lesser eye's peak cost above the mean cost of the paths
};

struct EyePathsResult {
  std::vector<std::vector<cv::Point>> paths;  ///< optimal paths, in cost-image pixels
  EyePair eyes;
};

/// Lays a lattice over `band` of `cost` (CV_8UC1, high = unlike skin or dark) and, for
/// each pair of end points on its left and right sides, finds by Viterbi the cheapest
/// path that always steps right and at most one row up or down, staying where
/// `face_mask` (CV_8UC1) is non-zero. Eyes are the regions these paths avoid: lattice
/// cells no path visits with paths passing both above and below; of those, the pair
/// roughly horizontal, well separated and most costly is returned.
EyePathsResult FindEyes(const cv::Mat& cost, const cv::Mat& face_mask, const cv::Rect& band,
                        const EyePathsOptions& options);

/// The per-pixel path cost: distance from the skin model plus darkness, each 0-255,
/// mixed by `darkness_weight` in [0, 1]. Without a skin model pass an empty likelihood.
cv::Mat EyePathCost(const cv::Mat& gray, const cv::Mat& skin_likelihood, double darkness_weight);

}  // namespace gazed::headpose
