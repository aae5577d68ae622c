#include "recognition/orientation_filter.h"

#include <cstring>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "common/option_checks.h"

namespace gazed::recognition {

bool OrientationFilterOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.InRange("min_contrast", min_contrast, 0, 255);
  check.InRange("min_confidence", min_confidence, 0.0, 1.0);
  return check.Done(error);
}

namespace {

std::vector<OrientationEntry> Merged(const OrientationCatalog& catalog, const OrientationCatalog& steered) {
  std::vector<OrientationEntry> table = catalog.Table();
  if (steered.samples() == 0) return table;
  const std::vector<OrientationEntry> second = steered.Table();
  for (int code = 0; code < kAppearances; ++code) {
    const auto at = static_cast<size_t>(code);
    if (catalog.count(static_cast<PatchCode>(code)) > 0) continue;
    if (steered.count(static_cast<PatchCode>(code)) > 0 || table[at].confidence == 0) table[at] = second[at];
  }
  return table;
}

}  // namespace

OrientationFilter::OrientationFilter(const OrientationCatalog& catalog, const OrientationFilterOptions& options)
    : OrientationFilter(catalog, OrientationCatalog(), options) {}

OrientationFilter::OrientationFilter(const OrientationCatalog& catalog, const OrientationCatalog& steered,
                                     const OrientationFilterOptions& options)
    : options_(options), table_(Merged(catalog, steered)) {
  if (std::string why; !options.IsValid(&why)) throw std::invalid_argument("OrientationFilterOptions: " + why);
  for (OrientationEntry& entry : table_) {
    if (entry.confidence < options_.min_confidence) entry.confidence = 0;
  }
}

namespace {

// Sixteen neighbouring pixels' windows at once (GCC vector extensions: SSE2 on x86-64,
// NEON on ARM): the windows' codes and whether they have contrast enough.
using Bytes = uint8_t __attribute__((vector_size(16)));
using Words = uint16_t __attribute__((vector_size(32)));
constexpr int kLanes = 16;

Bytes Load(const uint8_t* p) {
  Bytes v;
  std::memcpy(&v, p, sizeof(v));
  return v;
}

// Windows with top-left pixels top_left[0 .. 15], whose thresholds (floor of the mean)
// are given: their codes' low and high bytes.
void Codes(const uint8_t* top_left, size_t stride, Bytes threshold, Bytes& low, Bytes& high) {
  low = Bytes{};
  high = Bytes{};
  for (int i = 0; i < kPatchSide * kPatchSide; ++i) {
    const Bytes above = reinterpret_cast<Bytes>(Load(top_left + (i / kPatchSide) * stride + i % kPatchSide) > threshold);
    if (i < 8) low |= above & static_cast<uint8_t>(1u << i);
    else high |= above & static_cast<uint8_t>(1u << (i - 8));
  }
}

}  // namespace

OrientationMap OrientationFilter::Apply(const cv::Mat& grey) const {
  if (grey.type() != CV_8UC1 || grey.cols < kPatchSide || grey.rows < kPatchSide) {
    throw std::invalid_argument("OrientationFilter: the image must be CV_8UC1 and at least 4x4");
  }
  OrientationMap map{cv::Mat::zeros(grey.size(), CV_32FC1), cv::Mat::zeros(grey.size(), CV_32FC1)};
  const size_t stride = grey.step;
  const auto look_up = [&](PatchCode code, float* angle, float* strength) {
    const OrientationEntry& entry = table_[code];
    *angle = entry.angle_rad;
    *strength = entry.confidence;
  };
  // Every window's threshold and span, by OpenCV's vectorised box filter and morphology:
  // pixel (x, y)'s window runs from (x - 2, y - 2), a 4x4 kernel anchored at (2, 2).
  const cv::Size window(kPatchSide, kPatchSide);
  const cv::Point anchor(2, 2);
  cv::Mat sums, threshold, hi, lo;
  cv::boxFilter(grey, sums, CV_16U, window, anchor, false, cv::BORDER_REPLICATE);
  sums.convertTo(threshold, CV_8U, 1.0 / 16, -0.5 + 1.0 / 64);  // floor(sum / 16), rounded back from the nearest
  const cv::Mat box = cv::getStructuringElement(cv::MORPH_RECT, window, anchor);
  cv::dilate(grey, hi, box, anchor, 1, cv::BORDER_REPLICATE);
  cv::erode(grey, lo, box, anchor, 1, cv::BORDER_REPLICATE);
  const cv::Mat contrasted = (hi - lo) >= options_.min_contrast;
  for (int y = 2; y + 1 < grey.rows; ++y) {
    float* angle = map.angle.ptr<float>(y);
    float* strength = map.strength.ptr<float>(y);
    const uint8_t* top = grey.ptr<uint8_t>(y - 2);
    const uint8_t* thresholds = threshold.ptr<uint8_t>(y);
    const uint8_t* enough = contrasted.ptr<uint8_t>(y);
    int x = 2;
    for (; x + kLanes < grey.cols; x += kLanes) {  // lanes x .. x + 15 read up to column x + 16
      Bytes low, high;
      Codes(top + (x - 2), stride, Load(thresholds + x), low, high);
      for (int i = 0; i < kLanes; ++i) {
        if (enough[x + i]) look_up(static_cast<PatchCode>(low[i] | high[i] << 8), angle + x + i, strength + x + i);
      }
    }
    for (; x + 1 < grey.cols; ++x) {
      const Appearance seen = AppearanceOf(top + (x - 2), stride);
      if (seen.contrast >= options_.min_contrast) look_up(seen.code, angle + x, strength + x);
    }
  }
  return map;
}

}  // namespace gazed::recognition
