#include "recognition/orientation_filter.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "recognition/steerable_filter.h"
#include "recognition/steered_samples.h"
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

// A robot that has poked nothing yet reads the disc's and the square's outlines with what
// the steerable filter taught it from a frame.
TEST(OrientationFilterTest, TheSteerableFiltersTeachingReadsWhatPokingHasNotShown) {
  const cv::Mat image = testing::DiscAndSquare();
  cv::Mat rgb;
  cv::cvtColor(image, rgb, cv::COLOR_GRAY2RGB);
  OrientationCatalog steered;
  EXPECT_GT(LearnSteered(rgb, steered), 200);
  EXPECT_EQ(Scored(OrientationFilter(OrientationCatalog()).Apply(image), true).found, 0) << "nothing poked, nothing read";
  const OrientationMap map = OrientationFilter(OrientationCatalog(), steered).Apply(image);
  for (const bool disc : {true, false}) {
    SCOPED_TRACE(disc ? "disc" : "square");
    const Score read = Scored(map, disc);
    EXPECT_LT(read.median_deg, 10);
    EXPECT_GT(read.found, 0.8);
  }
  OrientationCatalog flat;
  EXPECT_EQ(LearnSteered(cv::Mat(40, 40, CV_8UC3, cv::Scalar(90, 90, 90)), flat), 0);
  EXPECT_THROW(LearnSteered(image, flat), std::invalid_argument) << "grey, not RGB";
}

// What poking saw wins over what the steerable filter saw, appearance by appearance.
TEST(OrientationFilterTest, PokingsAngleWinsOverTheSteerableFilters) {
  cv::Mat image(20, 20, CV_8UC1, cv::Scalar(60));
  image.colRange(10, 20).setTo(200);  // a vertical edge: pi / 2
  cv::Mat rgb;
  cv::cvtColor(image, rgb, cv::COLOR_GRAY2RGB);
  OrientationCatalog steered, poked;
  LearnSteered(rgb, steered);
  for (int x = 0; x + kPatchSide <= image.cols; ++x) {
    const Appearance seen = AppearanceOf(image.ptr<uint8_t>(5) + x, image.step);
    if (seen.contrast > 0) poked.Add(seen.code, 0);  // a wrong lesson (its mirror image agrees), to tell the two apart
  }
  const OrientationMap by_steered = OrientationFilter(OrientationCatalog(), steered).Apply(image);
  const OrientationMap by_poking = OrientationFilter(poked, steered).Apply(image);
  ASSERT_GT(by_steered.strength.at<float>(10, 10), 0);
  EXPECT_NEAR(by_steered.angle.at<float>(10, 10), std::numbers::pi / 2, 0.1);
  ASSERT_GT(by_poking.strength.at<float>(10, 10), 0);
  EXPECT_LT(OrientationDifference(by_poking.angle.at<float>(10, 10), 0), 1e-3);
}

}  // namespace
}  // namespace gazed::recognition
