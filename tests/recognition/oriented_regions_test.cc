#include "recognition/oriented_regions.h"

#include <numbers>

#include <gtest/gtest.h>

#include "recognition/orientation_map.h"

namespace gazed::recognition {
namespace {

constexpr double kPi = std::numbers::pi;

// An orientation map with a horizontal bar and a vertical one, apart.
OrientationMap TwoBars() {
  OrientationMap map{cv::Mat::zeros(60, 80, CV_32FC1), cv::Mat::zeros(60, 80, CV_32FC1)};
  map.strength(cv::Rect(10, 10, 30, 3)).setTo(1);  // angle 0
  map.angle(cv::Rect(50, 20, 3, 25)).setTo(kPi / 2);
  map.strength(cv::Rect(50, 20, 3, 25)).setTo(1);
  return map;
}

// Growing alone, nothing cut.
OrientedRegionOptions Uncut() {
  OrientedRegionOptions options;
  options.max_length_px = 0;
  return options;
}

TEST(OrientedRegionsTest, ContiguousPixelsOfOneOrientationAreOneRegion) {
  const OrientedRegions found = GrowOrientedRegions(TwoBars(), Uncut());
  ASSERT_EQ(found.regions.size(), 2u);
  const OrientedRegion& horizontal = found.regions[0];  // 90 px against 75
  EXPECT_EQ(horizontal.area_px, 90);
  EXPECT_LT(OrientationDifference(horizontal.angle_rad, 0), 1e-6);
  EXPECT_NEAR(horizontal.length_px, 30, 1e-6);
  EXPECT_NEAR(horizontal.centre.x, 24.5, 1e-4);
  EXPECT_EQ(horizontal.box, cv::Rect(10, 10, 30, 3));
  EXPECT_LT(OrientationDifference(found.regions[1].angle_rad, kPi / 2), 1e-6);
  EXPECT_NEAR(found.regions[1].length_px, 25, 1e-6);
  EXPECT_EQ(found.labels.at<int>(11, 20), 1);
  EXPECT_EQ(found.labels.at<int>(30, 51), 2);
  EXPECT_EQ(found.labels.at<int>(0, 0), 0);
}

TEST(OrientedRegionsTest, ATurnBeyondTheToleranceSplitsARegion) {
  OrientationMap map = TwoBars();
  map.angle(cv::Rect(25, 10, 15, 3)).setTo(kPi / 4);  // the bar's right half turned 45 deg
  EXPECT_EQ(GrowOrientedRegions(map, Uncut()).regions.size(), 3u);
  OrientedRegionOptions loose = Uncut();
  loose.max_angle_deg = 50;
  EXPECT_EQ(GrowOrientedRegions(map, loose).regions.size(), 2u);
}

TEST(OrientedRegionsTest, TheSizeThresholdRisesToKeepTheCountBounded) {
  OrientationMap map{cv::Mat::zeros(100, 100, CV_32FC1), cv::Mat::zeros(100, 100, CV_32FC1)};
  for (int i = 0; i < 40; ++i) {  // forty bars, 10 to 49 px long
    map.strength(cv::Rect(2, 2 * i + 10 - 9, 10 + i, 1)).setTo(1);
  }
  OrientedRegionOptions few = Uncut();
  few.max_regions = 10;
  few.complete_gap_px = 0;  // bars side by side would be joined
  const OrientedRegions found = GrowOrientedRegions(map, few);
  ASSERT_EQ(found.regions.size(), 10u);
  EXPECT_EQ(found.regions.back().area_px, 40) << "the ten largest";
  EXPECT_EQ(found.min_area_px, 40);
  OrientedRegionOptions bad;
  bad.max_regions = 0;
  EXPECT_THROW(GrowOrientedRegions(map, bad), std::invalid_argument);
  EXPECT_THROW(GrowOrientedRegions({cv::Mat::zeros(5, 5, CV_32FC1), cv::Mat::zeros(5, 6, CV_32FC1)}), std::invalid_argument);
}

// Thesis 5.12: a bar broken by a gap is one region again; a bar at another angle, or one
// parallel but farther off the line, is not joined to it; past the gap, nothing is.
TEST(OrientedRegionsTest, BrokenEdgesAreCompleted) {
  OrientationMap map{cv::Mat::zeros(100, 120, CV_32FC1), cv::Mat::zeros(100, 120, CV_32FC1)};
  map.strength(cv::Rect(5, 20, 30, 2)).setTo(1);   // a horizontal bar ...
  map.strength(cv::Rect(41, 20, 30, 2)).setTo(1);  // ... broken 6 px
  map.strength(cv::Rect(5, 40, 30, 2)).setTo(1);   // parallel, 20 px below: another edge
  map.strength(cv::Rect(90, 5, 2, 30)).setTo(1);   // vertical
  map.angle(cv::Rect(90, 5, 2, 30)).setTo(std::numbers::pi / 2);
  map.strength(cv::Rect(5, 70, 30, 2)).setTo(1);   // a bar broken 20 px: too far
  map.strength(cv::Rect(55, 70, 30, 2)).setTo(1);
  const OrientedRegions found = GrowOrientedRegions(map, Uncut());
  ASSERT_EQ(found.regions.size(), 5u);
  EXPECT_EQ(found.regions[0].area_px, 120) << "the broken bar, whole";
  EXPECT_NEAR(found.regions[0].length_px, 66, 1);
  EXPECT_EQ(found.labels.at<int>(20, 10), found.labels.at<int>(20, 60)) << "both pieces are its pixels";
  OrientedRegionOptions none = Uncut();
  none.complete_gap_px = 0;
  EXPECT_EQ(GrowOrientedRegions(map, none).regions.size(), 6u);
  none.complete_offset_px = -1;
  EXPECT_THROW(GrowOrientedRegions(map, none), std::invalid_argument);
}

// A long edge is cut into equal pieces no longer than max_length_px, each of its
// orientation and together its pixels; a short one is left whole.
TEST(OrientedRegionsTest, ALongEdgeIsCutIntoEqualPieces) {
  OrientedRegionOptions options;
  options.max_length_px = 20;
  const OrientedRegions found = GrowOrientedRegions(TwoBars(), options);  // 30 px and 25 px bars
  ASSERT_EQ(found.regions.size(), 4u);
  int area = 0;
  for (const OrientedRegion& r : found.regions) {
    EXPECT_LE(r.length_px, 20);
    EXPECT_GE(r.length_px, 12);
    area += r.area_px;
  }
  EXPECT_EQ(area, 90 + 75);
  EXPECT_NE(found.labels.at<int>(11, 12), found.labels.at<int>(11, 37)) << "the horizontal bar's two ends";
  const OrientedRegion& piece = found.regions[static_cast<size_t>(found.labels.at<int>(11, 12) - 1)];
  EXPECT_LT(OrientationDifference(piece.angle_rad, 0), 1e-6);
  EXPECT_NEAR(piece.centre.x, 17, 0.01) << "the left half, x 10 to 24";
  options.max_length_px = 40;
  EXPECT_EQ(GrowOrientedRegions(TwoBars(), options).regions.size(), 2u);
  options.max_length_px = -1;
  EXPECT_THROW(GrowOrientedRegions(TwoBars(), options), std::invalid_argument);
}

}  // namespace
}  // namespace gazed::recognition
