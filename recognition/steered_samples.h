#pragma once

#include <string>

#include <opencv2/core/mat.hpp>

#include "recognition/orientation_catalog.h"

namespace gazed::recognition {

struct SteeredSamplingOptions {
  /// A pixel is sampled where the steerable filter's strength is at least this share of
  /// the frame's strongest, (0, 1].
  double min_share = 0.1;
  /// ... and its 4x4 window's grey levels span at least this, [0, 255], as the boundary's.
  int min_contrast = 12;

  /// True if every field is in range; else false naming each offending field.
  bool IsValid(std::string* error) const;
};

/// Teaches `catalog` the steerable filter's reading of a whole frame (`rgb`, CV_8UC3 RGB):
/// every window where the filter is strong, labelled with its orientation. A robot that has
/// poked a few objects has seen a few hundred boundary windows, and reads the edges of an
/// object turned a new way by guesswork; the frames of those pokes, read by the filter the
/// catalog is compared with, are a second teacher for the appearances poking has not shown
/// it (OrientationFilter's `steered`). Returns the samples added.
/// @throws std::invalid_argument for an image that is not CV_8UC3 or for bad options.
int LearnSteered(const cv::Mat& rgb, OrientationCatalog& catalog, const SteeredSamplingOptions& options = {});

}  // namespace gazed::recognition
