#include "recognition/view_signature.h"

#include <gtest/gtest.h>
#include <opencv2/imgproc.hpp>

#include "tests/recognition/synthetic_views.h"

namespace gazed::recognition {
namespace {

struct Drawn {
  cv::Mat rgb, mask;
};

// A rectangle of `colour`, `w` x `h`, turned by `angle` deg, with a stripe across it.
Drawn Rectangle(cv::Scalar colour, float w, float h, float angle) {
  Drawn d{cv::Mat(120, 160, CV_8UC3, cv::Scalar(110, 105, 100)), cv::Mat::zeros(120, 160, CV_8UC1)};
  cv::Point2f corners[4];
  cv::RotatedRect({80, 60}, {w, h}, angle).points(corners);
  const std::vector<cv::Point> polygon(corners, corners + 4);
  cv::fillConvexPoly(d.rgb, polygon, colour);
  cv::fillConvexPoly(d.mask, polygon, cv::Scalar(255));
  cv::RotatedRect({80, 60}, {w, 4}, angle).points(corners);
  cv::fillConvexPoly(d.rgb, std::vector<cv::Point>(corners, corners + 4), colour * 0.5);
  return d;
}

Drawn Disc(cv::Scalar colour, int radius) {
  Drawn d{cv::Mat(120, 160, CV_8UC3, cv::Scalar(110, 105, 100)), cv::Mat::zeros(120, 160, CV_8UC1)};
  cv::circle(d.rgb, {80, 60}, radius, colour, cv::FILLED);
  cv::circle(d.mask, {80, 60}, radius, cv::Scalar(255), cv::FILLED);
  return d;
}

TEST(ViewSignatureTest, ViewsOfOneObjectAreNearerThanViewsOfAnother) {
  const OrientationFilter filter(testing::TaughtCatalog(150));
  const auto signature = [&](const Drawn& d) { return SignatureOf(d.rgb, d.mask, filter); };
  const ViewSignature red = signature(Rectangle({200, 40, 40}, 70, 30, 0));
  const ViewSignature red_turned = signature(Rectangle({200, 40, 40}, 70, 30, 35));
  const ViewSignature blue_disc = signature(Disc({40, 60, 200}, 25));
  EXPECT_GT(ColourSimilarity(red, red_turned), 0.8);
  EXPECT_LT(ColourSimilarity(red, blue_disc), 0.2);
  EXPECT_GT(OrientationSimilarity(red, red_turned), OrientationSimilarity(red, blue_disc)) << "turned: the histogram shifts";
  EXPECT_LT(ShapeDistance(red, red_turned), 0.3 * ShapeDistance(red, blue_disc)) << "Hu's moments do not turn";
  EXPECT_NEAR(OrientationSimilarity(red, red), 1.0, 1e-4);
  EXPECT_THROW(SignatureOf(red_turned.colour, cv::Mat(), filter), std::invalid_argument);
}

}  // namespace
}  // namespace gazed::recognition
