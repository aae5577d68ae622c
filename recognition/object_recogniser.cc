#include "recognition/object_recogniser.h"

#include <algorithm>

#include <opencv2/imgproc.hpp>

#include "recognition/view_regions.h"
#include "recognition/view_signature.h"

namespace gazed::recognition {

ObjectRecogniser::ObjectRecogniser(const OrientationFilter& filter, const PairHashOptions& hashing,
                                   const OrientedRegionOptions& regions)
    : filter_(filter), regions_(regions), hash_(hashing) {}

int ObjectRecogniser::AddView(int object, const cv::Mat& rgb, const cv::Mat& mask) {
  const cv::Mat colour = ColourHistogram(rgb, mask);  // checks the view first
  const OrientedRegions regions = RegionsOf(rgb, filter_, regions_);
  const int entered = hash_.AddView(object, regions, rgb, mask);
  colours_[object].push_back(colour);
  directions_[object].push_back(EdgeDirections(regions, mask));
  return entered;
}

void ObjectRecogniser::Forget(int object) {
  hash_.Forget(object);
  colours_.erase(object);
  directions_.erase(object);
}

double ObjectRecogniser::ColourSimilarity(int object, const cv::Mat& colour) const {
  const auto views = colours_.find(object);
  double best = 0;
  if (views == colours_.end()) return best;
  for (const cv::Mat& view : views->second) best = std::max(best, cv::compareHist(colour, view, cv::HISTCMP_INTERSECT));
  return best;
}

std::vector<Detection> ObjectRecogniser::Recognise(const cv::Mat& rgb) const {
  return Recognise(RegionsOf(rgb, filter_, regions_), rgb);
}

namespace {

// A proposal with more of its segmentation than this on a stronger one's is explained by it.
constexpr double kExplainedAway = 0.5;

bool OnMask(const OrientedRegion& r, const cv::Mat& mask) {
  const cv::Point at(r.centre);
  return cv::Rect(0, 0, mask.cols, mask.rows).contains(at) && mask.at<uint8_t>(at) != 0;
}

// The share of the edges on a proposal's segmentation that its votes came from: a simple
// shape (a ball's outline) matches part of any thing of its colour, but cannot account
// for the other thing's inner edges (a cube's faces, a label).
double Explained(const Detection& d, const OrientedRegions& regions) {
  std::vector<bool> implicated(regions.regions.size(), false);
  for (const int i : d.implicated) implicated[static_cast<size_t>(i)] = true;
  double on = 0, explained = 0;
  for (size_t i = 0; i < regions.regions.size(); ++i) {
    const OrientedRegion& r = regions.regions[i];
    if (!OnMask(r, d.mask)) continue;
    on += r.area_px;
    explained += implicated[i] ? r.area_px : 0;
  }
  return on > 0 ? explained / on : 0;
}

}  // namespace

std::vector<float> ObjectRecogniser::EdgeDirections(const OrientedRegions& regions, const cv::Mat& mask) {
  std::vector<float> bins(kEdgeBins, 0);
  double total = 0;
  for (const OrientedRegion& r : regions.regions) {
    if (!OnMask(r, mask)) continue;
    bins[static_cast<size_t>(std::min(kEdgeBins - 1, static_cast<int>(r.angle_rad / CV_PI * kEdgeBins)))] += static_cast<float>(r.area_px);
    total += r.area_px;
  }
  for (float& b : bins) b = total > 0 ? static_cast<float>(b / total) : 0.0f;
  return bins;
}

double ObjectRecogniser::EdgeSimilarity(int object, const std::vector<float>& directions) const {
  double best = 0;
  for (const std::vector<float>& view : directions_.at(object)) {
    for (int shift = 0; shift < kEdgeBins; ++shift) {  // the object may have turned
      double sum = 0;
      for (int i = 0; i < kEdgeBins; ++i) sum += std::min(directions[static_cast<size_t>(i)], view[static_cast<size_t>((i + shift) % kEdgeBins)]);
      best = std::max(best, sum);
    }
  }
  return best;
}

std::vector<Detection> ObjectRecogniser::Recognise(const OrientedRegions& regions, const cv::Mat& rgb) const {
  std::vector<Detection> found = hash_.Match(regions, rgb);
  for (Detection& d : found) {
    if (cv::countNonZero(d.mask) == 0) {
      d.votes = 0;
      continue;
    }
    d.votes *= ColourSimilarity(d.object, ColourHistogram(rgb, d.mask)) * Explained(d, regions) *
               EdgeSimilarity(d.object, EdgeDirections(regions, d.mask));
  }
  std::erase_if(found, [](const Detection& d) { return d.votes <= 0; });
  std::sort(found.begin(), found.end(), [](const Detection& a, const Detection& b) { return a.votes > b.votes; });
  // Explaining away: a proposal lying mostly on a stronger one's segmentation is that
  // object, seen through a view that took some of it in (a poke that moved both) or
  // through a simple shape of its colour.
  std::vector<Detection> kept;
  for (Detection& d : found) {
    const double area = cv::countNonZero(d.mask);
    const bool explained = std::any_of(kept.begin(), kept.end(), [&](const Detection& stronger) {
      return cv::countNonZero(d.mask & stronger.mask) > kExplainedAway * area;
    });
    if (!explained) kept.push_back(std::move(d));
  }
  return kept;
}

}  // namespace gazed::recognition
