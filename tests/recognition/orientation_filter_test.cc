#include "recognition/orientation_filter.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "recognition/steerable_filter.h"
#include "tests/recognition/synthetic_views.h"

namespace gazed::recognition {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

using testing::TaughtCatalog;

// The true outline direction near (x, y) of DiscAndSquare's disc (`disc`) or square, or
// NaN away from that outline.
double TrueAngle(int x, int y, bool disc) {
  if (disc) {
    const double r = std::hypot(x - 20, y - 32);
    return std::abs(r - 12) < 1.5 ? std::atan2(y - 32, x - 20) + std::numbers::pi / 2 : std::nan("");
  }
  const bool in_x = x >= 41 && x <= 54, in_y = y >= 23 && y <= 40;  // the sides, less the corners
  if (in_x && (std::abs(y - 20) <= 1 || std::abs(y - 44) <= 1)) return 0;
  if (in_y && (std::abs(x - 38) <= 1 || std::abs(x - 58) <= 1)) return std::numbers::pi / 2;
  return std::nan("");
}

struct Score {
  double median_deg = 0;  ///< error on the outline pixels given an orientation
  double found = 0;       ///< share of outline pixels given one
};

Score Scored(const OrientationMap& map, bool disc) {
  std::vector<double> errors;
  int outline = 0;
  for (int y = 0; y < map.angle.rows; ++y) {
    for (int x = 0; x < map.angle.cols; ++x) {
      const double truth = TrueAngle(x, y, disc);
      if (std::isnan(truth)) continue;
      ++outline;
      if (map.strength.at<float>(y, x) > 0) errors.push_back(OrientationDifference(map.angle.at<float>(y, x), truth));
    }
  }
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  return {errors.empty() ? 90.0 : errors[errors.size() / 2] / kDeg, static_cast<double>(errors.size()) / outline};
}

// Figure 4-9: the catalog, taught by 300 poked views' boundaries, reads the disc's and the
// square's outlines as the steerable filter does.
TEST(OrientationFilterTest, ACatalogTaughtByPokedBoundariesReadsTheDiscAndSquare) {
  const OrientationCatalog catalog = TaughtCatalog(300);
  const CatalogCoverage coverage = catalog.Coverage();
  EXPECT_GT(coverage.seen, 5000);
  const cv::Mat image = testing::DiscAndSquare();
  const OrientationMap map = OrientationFilter(catalog).Apply(image);
  const OrientationMap steered = SteerableFilter().Apply(image);
  for (const bool disc : {true, false}) {
    const Score learned = Scored(map, disc), reference = Scored(steered, disc);
    SCOPED_TRACE(disc ? "disc" : "square");
    EXPECT_LT(learned.median_deg, 10);
    EXPECT_GT(learned.found, 0.8);
    EXPECT_LT(reference.median_deg, 5);
  }
}

TEST(OrientationFilterTest, AFlatOrNoisyGroundHasNoOrientation) {
  const OrientationFilter filter(TaughtCatalog(50));
  cv::Mat noisy(60, 80, CV_8UC1, cv::Scalar(128));
  cv::Mat noise(noisy.size(), CV_8UC1);
  cv::randn(noise, 0, 2);
  noisy += noise;
  const OrientationMap map = filter.Apply(noisy);
  EXPECT_EQ(cv::countNonZero(map.strength), 0);
  EXPECT_THROW(filter.Apply(cv::Mat(3, 3, CV_8UC1)), std::invalid_argument);
  EXPECT_THROW(filter.Apply(cv::Mat(30, 30, CV_8UC3)), std::invalid_argument);
  OrientationFilterOptions bad;
  bad.min_confidence = 2;
  EXPECT_THROW(OrientationFilter(OrientationCatalog(), bad), std::invalid_argument);
}

}  // namespace
}  // namespace gazed::recognition
