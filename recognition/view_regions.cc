#include "recognition/view_regions.h"

#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace gazed::recognition {

OrientedRegions RegionsOf(const cv::Mat& rgb, const OrientationFilter& filter, const OrientedRegionOptions& options) {
  if (rgb.type() != CV_8UC3) throw std::invalid_argument("RegionsOf: the image must be CV_8UC3 RGB");
  cv::Mat grey;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  return GrowOrientedRegions(filter.Apply(grey), options);
}

}  // namespace gazed::recognition
