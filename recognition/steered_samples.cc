#include "recognition/steered_samples.h"

#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "common/option_checks.h"
#include "recognition/patch_code.h"
#include "recognition/steerable_filter.h"

namespace gazed::recognition {

bool SteeredSamplingOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.InRange("min_share", min_share, 1e-6, 1.0);
  check.InRange("min_contrast", min_contrast, 0, 255);
  return check.Done(error);
}

int LearnSteered(const cv::Mat& rgb, OrientationCatalog& catalog, const SteeredSamplingOptions& options) {
  if (std::string why; !options.IsValid(&why)) throw std::invalid_argument("SteeredSamplingOptions: " + why);
  if (rgb.type() != CV_8UC3) throw std::invalid_argument("LearnSteered: the frame must be CV_8UC3 RGB");
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  const OrientationMap map = SteerableFilter().Apply(grey);
  double strongest = 0;
  cv::minMaxLoc(map.strength, nullptr, &strongest);
  const auto min_strength = static_cast<float>(options.min_share * strongest);
  int added = 0;
  // Pixel (x, y) has the window from (x - 2, y - 2), as the memory-based filter reads it.
  for (int y = 2; y + 1 < grey.rows; ++y) {
    const float* strength = map.strength.ptr<float>(y);
    const float* angle = map.angle.ptr<float>(y);
    for (int x = 2; x + 1 < grey.cols; ++x) {
      if (strength[x] <= 0 || strength[x] < min_strength) continue;
      const Appearance seen = AppearanceOf(grey.ptr<uint8_t>(y - 2) + x - 2, grey.step);
      if (seen.contrast < options.min_contrast) continue;
      catalog.Add(seen.code, angle[x]);
      ++added;
    }
  }
  return added;
}

}  // namespace gazed::recognition
