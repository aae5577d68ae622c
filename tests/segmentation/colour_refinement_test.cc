#include "segmentation/colour_refinement.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "segmentation/region_features.h"

namespace gazed::segmentation {
namespace {

cv::Mat Box(cv::Size size, const cv::Rect& r) {
  cv::Mat m = cv::Mat::zeros(size, CV_8UC1);
  m(r).setTo(255);
  return m;
}

// A red square at (60, 40), 40 px, on grey, with camera noise.
cv::Mat Drawn() {
  cv::Mat rgb(120, 160, CV_16SC3, cv::Scalar(120, 120, 120)), noise(rgb.size(), CV_16SC3), out;
  cv::rectangle(rgb, cv::Rect(60, 40, 40, 40), cv::Scalar(200, 40, 40), cv::FILLED);
  cv::randn(noise, cv::Scalar::all(0), cv::Scalar::all(4));
  cv::Mat(rgb + noise).convertTo(out, CV_8UC3);
  return out;
}

TEST(ColourRefinementTest, AFigureAFewPixelsOffMovesToTheColourEdge) {
  const cv::Mat rgb = Drawn();
  const cv::Rect object(60, 40, 40, 40);
  const cv::Mat off = Box(rgb.size(), cv::Rect(64, 37, 40, 40));  // 4 px right, 3 up, as a motion rim leaves it
  ASSERT_LT(MaskIoU(off, Box(rgb.size(), object)), 0.75);
  const cv::Mat refined = RefineByColour(off, rgb, cv::Mat());
  EXPECT_GT(MaskIoU(refined, Box(rgb.size(), object)), 0.95);
}

TEST(ColourRefinementTest, GroundStaysGroundWhateverItsColour) {
  cv::Mat rgb = Drawn();
  const cv::Rect arm(40, 40, 20, 40);  // the object's colour, touching it: the arm, say
  cv::rectangle(rgb, arm, cv::Scalar(200, 40, 40), cv::FILLED);
  const cv::Mat figure = Box(rgb.size(), cv::Rect(62, 42, 36, 36));
  const cv::Mat ground = Box(rgb.size(), arm);
  const cv::Mat refined = RefineByColour(figure, rgb, ground);
  EXPECT_EQ(cv::countNonZero(refined & ground), 0);
  EXPECT_GT(MaskIoU(refined, Box(rgb.size(), cv::Rect(60, 40, 40, 40))), 0.9);
}

TEST(ColourRefinementTest, NoIterationsOrNoFigureLeaveTheFigureAsItIs) {
  const cv::Mat rgb = Drawn();
  const cv::Mat figure = Box(rgb.size(), cv::Rect(64, 37, 40, 40));
  ColourRefinementOptions none;
  none.iterations = 0;
  EXPECT_EQ(cv::countNonZero(RefineByColour(figure, rgb, cv::Mat(), none) != figure), 0);
  const cv::Mat empty = cv::Mat::zeros(rgb.size(), CV_8UC1);
  EXPECT_EQ(cv::countNonZero(RefineByColour(empty, rgb, cv::Mat())), 0);
}

TEST(ColourRefinementTest, MismatchedInputsAndBadOptionsAreRefused) {
  const cv::Mat rgb = Drawn(), figure = cv::Mat::zeros(rgb.size(), CV_8UC1);
  EXPECT_THROW(RefineByColour(figure, cv::Mat(60, 80, CV_8UC3), cv::Mat()), std::invalid_argument);
  EXPECT_THROW(RefineByColour(figure, rgb, cv::Mat(60, 80, CV_8UC1)), std::invalid_argument);
  EXPECT_THROW(RefineByColour(cv::Mat(rgb.size(), CV_32FC1), rgb, cv::Mat()), std::invalid_argument);
  ColourRefinementOptions bad;
  bad.iterations = 11;
  bad.core_px = -1;
  std::string error;
  EXPECT_FALSE(bad.IsValid(&error));
  EXPECT_EQ(error, "iterations 11 is not in [0, 10]; core_px -1 is not in [0, 16]");
  EXPECT_THROW(RefineByColour(figure, rgb, cv::Mat(), bad), std::invalid_argument);
}

}  // namespace
}  // namespace gazed::segmentation
