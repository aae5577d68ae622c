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
  const int entered = hash_.AddView(object, RegionsOf(rgb, filter_, regions_), rgb, mask);
  colours_[object].push_back(colour);
  return entered;
}

void ObjectRecogniser::Forget(int object) {
  hash_.Forget(object);
  colours_.erase(object);
}

std::vector<Detection> ObjectRecogniser::Recognise(const cv::Mat& rgb) const {
  return Recognise(RegionsOf(rgb, filter_, regions_), rgb);
}

std::vector<Detection> ObjectRecogniser::Recognise(const OrientedRegions& regions, const cv::Mat& rgb) const {
  std::vector<Detection> found = hash_.Match(regions, rgb);
  for (Detection& d : found) {
    double similarity = 0;
    if (cv::countNonZero(d.mask) > 0) {
      const cv::Mat seen = ColourHistogram(rgb, d.mask);
      for (const cv::Mat& view : colours_.at(d.object)) similarity = std::max(similarity, cv::compareHist(seen, view, cv::HISTCMP_INTERSECT));
    }
    d.votes *= similarity;
  }
  std::erase_if(found, [](const Detection& d) { return d.votes <= 0; });
  std::sort(found.begin(), found.end(), [](const Detection& a, const Detection& b) { return a.votes > b.votes; });
  return found;
}

}  // namespace gazed::recognition
