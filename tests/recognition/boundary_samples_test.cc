#include "recognition/boundary_samples.h"

#include <numbers>

#include <gtest/gtest.h>

#include "recognition/orientation_map.h"

namespace gazed::recognition {
namespace {

TEST(BoundarySamplesTest, ARectanglesSidesAreSampledWithTheirDirections) {
  cv::Mat grey(80, 100, CV_8UC1, cv::Scalar(50)), mask = cv::Mat::zeros(80, 100, CV_8UC1);
  const cv::Rect box(30, 20, 40, 30);
  grey(box).setTo(180);
  mask(box).setTo(255);
  const std::vector<BoundarySample> samples = SampleBoundary(grey, mask);
  ASSERT_GT(samples.size(), 200u) << "about 140 boundary points, three windows each, less the corners'";
  int top = 0, left = 0;
  for (const BoundarySample& s : samples) {
    const cv::Point centre = s.at + cv::Point(2, 2);
    if (std::abs(centre.y - box.y) <= 2 && centre.x > box.x + 5 && centre.x < box.br().x - 5) {
      ++top;
      EXPECT_LT(OrientationDifference(s.angle_rad, 0), 1e-6);
    }
    if (std::abs(centre.x - box.x) <= 2 && centre.y > box.y + 5 && centre.y < box.br().y - 5) {
      ++left;
      EXPECT_LT(OrientationDifference(s.angle_rad, std::numbers::pi / 2), 1e-6);
    }
    EXPECT_NE(s.code, 0) << "every sampled window straddles the edge";
  }
  EXPECT_GT(top, 40);
  EXPECT_GT(left, 30);
}

TEST(BoundarySamplesTest, ABoundaryWithNoContrastGivesNoSamples) {
  const cv::Mat grey(80, 100, CV_8UC1, cv::Scalar(120));  // camouflaged: the object is the table's colour
  cv::Mat mask = cv::Mat::zeros(80, 100, CV_8UC1);
  mask(cv::Rect(30, 20, 40, 30)).setTo(255);
  EXPECT_TRUE(SampleBoundary(grey, mask).empty());
  EXPECT_TRUE(SampleBoundary(grey, cv::Mat::zeros(80, 100, CV_8UC1)).empty()) << "no object";
  EXPECT_THROW(SampleBoundary(grey, cv::Mat::zeros(40, 100, CV_8UC1)), std::invalid_argument);
  BoundarySamplingOptions bad;
  bad.side_px = 9;
  EXPECT_THROW(SampleBoundary(grey, mask, bad), std::invalid_argument);
}

}  // namespace
}  // namespace gazed::recognition
