#pragma once

#include <optional>
#include <vector>

#include <opencv2/core.hpp>

namespace gazed::tracking {

/// A hue-saturation histogram of a region, normalised to sum 1: what the egomap keeps of a
/// target to notice later that it is gone (thesis 8.6). Brightness is left out so shading
/// changes little.
class ColourHistogram {
 public:
  static constexpr int kHueBins = 16, kSaturationBins = 8;

  ColourHistogram() = default;
  /// Of `region` (clipped to the image) of an RGB CV_8UC3 image; pixels too dark or too
  /// grey to have a hue count in no bin. @throws std::invalid_argument if `bins` is not
  /// kHueBins * kSaturationBins values.
  static ColourHistogram Of(const cv::Mat& rgb, const cv::Rect& region);
  static ColourHistogram FromBins(std::vector<float> bins);

  /// Bhattacharyya coefficient in [0, 1]: 1 for identical histograms, 0 for disjoint.
  double Similarity(const ColourHistogram& other) const;
  const std::vector<float>& bins() const { return bins_; }
  bool empty() const { return bins_.empty(); }

  /// Bin of an HSV pixel (OpenCV ranges), or -1 if it has no reliable hue.
  static int BinOf(const cv::Vec3b& hsv);

 private:
  std::vector<float> bins_;
};

/// Where in `window` of `rgb` a `patch_px`-square patch looks most like `histogram`
/// (back-projection, then the patch compared): the local search of refixation.
/// nullopt if nothing in the window has the histogram's colours.
struct HistogramMatch {
  cv::Point2d pixel;
  double similarity = 0;
};
std::optional<HistogramMatch> FindByHistogram(const cv::Mat& rgb, const ColourHistogram& histogram,
                                              const cv::Rect& window, int patch_px);

}  // namespace gazed::tracking
