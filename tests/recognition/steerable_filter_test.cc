#include "recognition/steerable_filter.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace gazed::recognition {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

// A straight step edge or a thin line through the image centre at `angle` (image axes).
cv::Mat Straight(double angle, bool line) {
  cv::Mat image(41, 41, CV_8UC1);
  for (int y = 0; y < image.rows; ++y) {
    for (int x = 0; x < image.cols; ++x) {
      const double across = -(x - 20) * std::sin(angle) + (y - 20) * std::cos(angle);
      const double v = line ? 60 + 130 * std::exp(-across * across / 0.8) : 60 + 130 / (1 + std::exp(-2 * across));
      image.at<uint8_t>(y, x) = cv::saturate_cast<uint8_t>(v);
    }
  }
  return image;
}

TEST(SteerableFilterTest, EdgesAndLinesAtAnyAngleAreFoundAlongThemselves) {
  const SteerableFilter filter;
  for (const bool line : {false, true}) {
    for (int degrees = 0; degrees < 180; degrees += 15) {
      const OrientationMap map = filter.Apply(Straight(degrees * kDeg, line));
      const double found = map.angle.at<float>(20, 20);
      EXPECT_LT(OrientationDifference(found, degrees * kDeg), 3 * kDeg)
          << (line ? "line" : "edge") << " at " << degrees << " deg read " << found / kDeg;
      const cv::Point flat(static_cast<int>(std::lround(20 - 12 * std::sin(degrees * kDeg))),
                           static_cast<int>(std::lround(20 + 12 * std::cos(degrees * kDeg))));  // 12 px across
      EXPECT_GT(map.strength.at<float>(20, 20), 10 * map.strength.at<float>(flat) + 1) << "on the edge, not in the flat";
    }
  }
}

TEST(SteerableFilterTest, BadInputIsRefused) {
  EXPECT_THROW(SteerableFilter().Apply(cv::Mat()), std::invalid_argument);
  SteerableOptions bad;
  bad.radius_px = 0;
  EXPECT_THROW(SteerableFilter{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace gazed::recognition
