#pragma once

#include <array>
#include <string>

#include <opencv2/core/mat.hpp>

#include "recognition/orientation_map.h"

namespace gazed::recognition {

struct SteerableOptions {
  /// Sample spacing of the filters in the units of Freeman and Adelson's G2 = (4x^2 - 2)
  /// exp(-(x^2 + y^2)) family, (0, 4]: 0.67 (theirs) puts the Gaussian's sigma at about
  /// one pixel, the scale of a 4x4 window.
  double spacing = 0.67;
  int radius_px = 4;  ///< taps either side of the centre, [1, 16]

  /// True if every field is in range; else false naming each offending field.
  bool IsValid(std::string* error) const;
};

/// Orientation from the steerable quadrature pair G2/H2 of Freeman and Adelson (1991),
/// the reference the memory-based filter is compared with (thesis figure 4-9): seven
/// separable basis filters, the oriented energy E(t) = G2(t)^2 + H2(t)^2 steered from
/// them, and the dominant orientation from E's second harmonic. The edge runs across the
/// direction of maximal energy. Strength is that harmonic's amplitude, in squared grey
/// levels. Thread-safe.
class SteerableFilter {
 public:
  /// @throws std::invalid_argument for bad options.
  explicit SteerableFilter(const SteerableOptions& options = {});

  /// @throws std::invalid_argument for an image that is not CV_8UC1 or is empty.
  OrientationMap Apply(const cv::Mat& grey) const;

 private:
  // The 1-D factors: g2 (2x^2 - 1) e, e, x e of G2; h (x^3 - 2.254x) e, (x^2 - 0.7515) e of H2.
  cv::Mat g2_, gauss_, odd_, h3_, h2_;
  // E's second harmonic as quadratic forms in the basis responses, (G2a, G2b, G2c) and
  // (H2a..H2d): C2 = g'G2 g + h'H2 h, C3 likewise (upper triangles, row by row).
  std::array<float, 6> g_cos_, g_sin_;
  std::array<float, 10> h_cos_, h_sin_;
};

}  // namespace gazed::recognition
