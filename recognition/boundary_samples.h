#pragma once

#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "recognition/orientation_catalog.h"
#include "recognition/patch_code.h"

namespace gazed::recognition {

struct BoundarySamplingOptions {
  /// Contour points either side of a point whose difference gives the boundary's
  /// direction there, [1, 16].
  int tangent_span = 3;
  /// Samples are also taken this far to either side of the boundary along its normal,
  /// px, [0, 4] (thesis 4.4: the filter's response is diffuse by design).
  int side_px = 1;
  /// A window whose grey levels span less than this shows no edge and is not sampled,
  /// [0, 255] (a camouflaged boundary, a saturated patch).
  int min_contrast = 12;

  /// True if every field is in range; else false naming each offending field.
  bool IsValid(std::string* error) const;
};

/// One 4x4 appearance on a boundary, labelled with the boundary's direction there.
struct BoundarySample {
  PatchCode code = 0;
  double angle_rad = 0;  ///< the boundary's direction, [0, pi), from +x towards +y
  cv::Point at;          ///< the window's top-left pixel
};

/// Samples the appearance of an object's boundary (thesis 4.3, figure 4-3): along the
/// outer contour of `mask` (CV_8UC1, non-zero on the object, e.g. a poke's mask), the 4x4
/// windows of `grey` (CV_8UC1, same size) centred on it and to either side, each with the
/// contour's direction from a discrete derivative of position along it.
/// @throws std::invalid_argument for images of other types or sizes, or bad options.
std::vector<BoundarySample> SampleBoundary(const cv::Mat& grey, const cv::Mat& mask,
                                           const BoundarySamplingOptions& options = {});

/// Teaches `catalog` the boundary of `mask` in `rgb` (CV_8UC3 RGB): every SampleBoundary
/// sample of its grey levels. Returns the samples added.
/// @throws std::invalid_argument as SampleBoundary, or for an image that is not CV_8UC3.
int LearnBoundary(const cv::Mat& rgb, const cv::Mat& mask, OrientationCatalog& catalog);

}  // namespace gazed::recognition
