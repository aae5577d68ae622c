// The minimum cut on the examples of thesis figure 3-7: what the perimeter cost groups, what
// it leaves apart, and what known background does to it.
#include "segmentation/min_cut.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <gtest/gtest.h>

namespace gazed::segmentation {
namespace {

struct Evidence {
  cv::Mat foreground = cv::Mat::zeros(80, 100, CV_32FC1);
  cv::Mat background = cv::Mat::zeros(80, 100, CV_32FC1);
  void Line(cv::Point a, cv::Point b) { cv::line(foreground, a, b, cv::Scalar(kCertain)); }
  void Patch(cv::Rect r) { background(r).setTo(kCertain); }
};

int Regions(const cv::Mat& figure) {
  cv::Mat labels;
  return cv::connectedComponents(figure, labels, 8) - 1;
}

TEST(MinCutTest, TwoLinesCloserThanTheirLengthMergeIntoOneRegion) {
  Evidence e;
  e.Line({20, 30}, {80, 30});  // w = 60, h = 20 < w
  e.Line({20, 50}, {80, 50});
  const cv::Mat figure = MinCutFigureGround(e.foreground, e.background);
  EXPECT_EQ(Regions(figure), 1);
  EXPECT_EQ(figure.at<uchar>(40, 50), 255) << "the space between the lines is enclosed";
  EXPECT_EQ(figure.at<uchar>(10, 50), 0);
}

TEST(MinCutTest, LinesFurtherApartThanTheirLengthStaySeparate) {
  Evidence e;
  e.Line({40, 10}, {55, 10});  // w = 15, h = 55 > w
  e.Line({40, 65}, {55, 65});
  const cv::Mat figure = MinCutFigureGround(e.foreground, e.background);
  EXPECT_EQ(Regions(figure), 2);
  EXPECT_EQ(figure.at<uchar>(38, 47), 0);
}

TEST(MinCutTest, KnownBackgroundBetweenTheLinesSplitsTheRegion) {
  Evidence e;
  e.Line({20, 30}, {80, 30});
  e.Line({20, 50}, {80, 50});
  e.Patch({30, 36, 40, 9});
  const cv::Mat figure = MinCutFigureGround(e.foreground, e.background);
  EXPECT_EQ(Regions(figure), 2);
  EXPECT_EQ(figure.at<uchar>(40, 50), 0);
}

TEST(MinCutTest, OnePercentOfRandomCertainLabelsDoesNotChangeTheShape) {
  Evidence e;
  cv::rectangle(e.foreground, cv::Rect(30, 20, 40, 40), cv::Scalar(kCertain), 1);
  cv::RNG rng(7);
  int flipped = 0;
  for (int y = 1; y < 79; ++y) {
    for (int x = 1; x < 99; ++x) {
      if (rng.uniform(0.0, 1.0) > 0.01) continue;
      ++flipped;
      (rng.uniform(0, 2) ? e.foreground : e.background).at<float>(y, x) = kCertain;
    }
  }
  ASSERT_GT(flipped, 40);
  const cv::Mat figure = MinCutFigureGround(e.foreground, e.background);
  cv::Mat truth = cv::Mat::zeros(figure.size(), CV_8UC1);
  cv::rectangle(truth, cv::Rect(30, 20, 40, 40), cv::Scalar(255), cv::FILLED);
  EXPECT_EQ(Regions(figure & truth), 1) << "the square is filled in, holes only at certain background";
  EXPECT_GT(cv::countNonZero(figure & truth), 1600 - flipped);
  // Certain foreground specks near the square are drawn into it rather than cut around
  // alone (the perimeter criterion's grouping), so the figure is somewhat larger.
  EXPECT_LT(cv::countNonZero(figure & ~truth), 0.3 * 1600);
}

TEST(MinCutTest, NoEvidenceGivesNoFigure) {
  Evidence e;
  EXPECT_EQ(cv::countNonZero(MinCutFigureGround(e.foreground, e.background)), 0);
}

TEST(MinCutTest, BadInputIsRefusedByName) {
  Evidence e;
  EXPECT_THROW(MinCutFigureGround(cv::Mat(), e.background), std::invalid_argument);
  EXPECT_THROW(MinCutFigureGround(e.foreground, cv::Mat::zeros(10, 10, CV_32FC1)), std::invalid_argument);
  cv::Mat negative = e.foreground.clone();
  negative.at<float>(3, 3) = -1;
  EXPECT_THROW(MinCutFigureGround(negative, e.background), std::invalid_argument);
  MinCutOptions options;
  options.assigned_factor = 0.5;
  std::string error;
  EXPECT_FALSE(options.IsValid(&error));
  EXPECT_EQ(error, "assigned_factor 0.5 is not >= 1");
}

}  // namespace
}  // namespace gazed::segmentation
