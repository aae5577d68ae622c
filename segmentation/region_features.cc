#include "segmentation/region_features.h"

#include <stdexcept>

#include <opencv2/imgproc.hpp>

namespace gazed::segmentation {

double MaskIoU(const cv::Mat& a, const cv::Mat& b) {
  const int either = cv::countNonZero(a | b);
  return either == 0 ? 0 : static_cast<double>(cv::countNonZero(a & b)) / either;
}

RegionFeatures DescribeRegion(const cv::Mat& mask, const cv::Mat& rgb) {
  if (mask.type() != CV_8UC1 || rgb.type() != CV_8UC3 || mask.size() != rgb.size() || mask.empty()) {
    throw std::invalid_argument("DescribeRegion: needs a CV_8UC1 mask and a CV_8UC3 image of one size");
  }
  RegionFeatures f;
  f.area_px = cv::countNonZero(mask);
  if (f.area_px == 0) return f;
  f.box = cv::boundingRect(mask);
  const cv::Moments m = cv::moments(mask, true);
  f.centroid = {m.m10 / m.m00, m.m01 / m.m00};
  cv::HuMoments(m, f.hu.data());
  cv::Mat hsv;
  cv::cvtColor(rgb, hsv, cv::COLOR_RGB2HSV);
  for (int y = f.box.y; y < f.box.br().y; ++y) {
    const uchar* inside = mask.ptr<uchar>(y);
    const cv::Vec3b* pixel = hsv.ptr<cv::Vec3b>(y);
    for (int x = f.box.x; x < f.box.br().x; ++x) {
      if (!inside[x]) continue;
      const int hue = pixel[x][0] * kHueBins / 180, saturation = pixel[x][1] * kSaturationBins / 256;
      f.histogram[static_cast<size_t>(hue * kSaturationBins + saturation)] += 1.0f / static_cast<float>(f.area_px);
    }
  }
  return f;
}

}  // namespace gazed::segmentation
