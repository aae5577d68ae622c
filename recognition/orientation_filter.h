#pragma once

#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

#include "recognition/orientation_catalog.h"
#include "recognition/orientation_map.h"

namespace gazed::recognition {

struct OrientationFilterOptions {
  /// A window whose grey levels span less than this has no orientation, [0, 255]: in a
  /// flat region noise alone picks the appearance.
  int min_contrast = 12;
  /// A table entry less confident than this gives no orientation, [0, 1].
  double min_confidence = 0.3;

  /// True if every field is in range; else false naming each offending field.
  bool IsValid(std::string* error) const;
};

/// The memory-based orientation filter (thesis 4.3): every pixel's 4x4 window, quantised
/// about its mean, is looked up in the catalog's table. Pixel (x, y) is given the window
/// from (x - 2, y - 2) to (x + 1, y + 1); a border two pixels wide (one on the right and
/// bottom) has none. Thread-safe once built.
class OrientationFilter {
 public:
  /// @throws std::invalid_argument for bad options.
  explicit OrientationFilter(const OrientationCatalog& catalog, const OrientationFilterOptions& options = {});
  /// The catalog poking taught, with `steered` (LearnSteered) for what it has not: an
  /// appearance takes what poking saw, else what the steerable filter saw, else the
  /// nearest of each one bit away (OrientationCatalog::Table()).
  OrientationFilter(const OrientationCatalog& catalog, const OrientationCatalog& steered,
                    const OrientationFilterOptions& options = {});

  /// The orientation map of `grey` (CV_8UC1, at least 4x4); strength is the table's
  /// confidence, in [min_confidence, 1] where there is one.
  /// @throws std::invalid_argument for an image of another type or smaller.
  OrientationMap Apply(const cv::Mat& grey) const;

 private:
  OrientationFilterOptions options_;
  std::vector<OrientationEntry> table_;  // confidences under min_confidence zeroed
};

}  // namespace gazed::recognition
