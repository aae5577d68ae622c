#include "segmentation/region_features.h"

#include <numeric>

#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

namespace gazed::segmentation {
namespace {

cv::Mat Rectangle(cv::Size size, double angle_deg) {
  cv::Mat mask = cv::Mat::zeros(240, 320, CV_8UC1);
  cv::Point2f corners[4];
  cv::RotatedRect({160, 120}, cv::Size2f(size), static_cast<float>(angle_deg)).points(corners);
  std::vector<cv::Point> polygon(corners, corners + 4);
  cv::fillConvexPoly(mask, polygon, cv::Scalar(255));
  return mask;
}

TEST(RegionFeaturesTest, AnisotropyTellsALongShapeFromASquareWhateverItsTurn) {
  const cv::Mat rgb(240, 320, CV_8UC3, cv::Scalar(200, 30, 30));
  const RegionFeatures square = DescribeRegion(Rectangle({40, 40}, 0), rgb);
  const RegionFeatures bar = DescribeRegion(Rectangle({80, 20}, 0), rgb);
  const RegionFeatures turned = DescribeRegion(Rectangle({80, 20}, 35), rgb);
  EXPECT_NEAR(square.area_px, 1600, 100);
  EXPECT_NEAR(square.centroid.x, 160, 1);
  EXPECT_LT(square.hu[1], 1e-3);
  EXPECT_GT(bar.hu[1], 0.05);  // ((a^2 - b^2) / 12ab)^2 = 0.098 for 80 x 20
  EXPECT_NEAR(turned.hu[1], bar.hu[1], 0.01) << "Hu's invariants do not change with rotation";
  const float total = std::accumulate(square.histogram.begin(), square.histogram.end(), 0.0f);
  EXPECT_NEAR(total, 1.0f, 1e-4);
  EXPECT_NEAR(square.histogram[kSaturationBins - 1], 1.0f, 1e-4) << "one red, saturated bin";
}

TEST(RegionFeaturesTest, AnEmptyMaskHasNoFeaturesAndBadInputThrows) {
  const cv::Mat rgb(240, 320, CV_8UC3, cv::Scalar(0, 0, 0));
  EXPECT_EQ(DescribeRegion(cv::Mat::zeros(240, 320, CV_8UC1), rgb).area_px, 0);
  EXPECT_THROW(DescribeRegion(cv::Mat::zeros(10, 10, CV_8UC1), rgb), std::invalid_argument);
}

}  // namespace
}  // namespace gazed::segmentation
