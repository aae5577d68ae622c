#include "service/camera/test_scene.h"

#include <cmath>

#include <opencv2/imgproc.hpp>

#include "common/units.h"
#include "service/base/demand.h"

namespace gazed {
namespace {

cv::Mat MakeBackground(cv::Size size) {
  cv::Mat background(size, CV_8UC3);
  const int cell = std::max(4, size.width / 16);
  for (int y = 0; y < size.height; ++y) {
    for (int x = 0; x < size.width; ++x) {
      // Wood-coloured gradient with a faint checker, so correlation has texture to hold.
      const bool dark = ((x / cell) + (y / cell)) % 2 == 0;
      const int shade = 150 + 60 * y / size.height - (dark ? 18 : 0);
      background.at<cv::Vec3b>(y, x) =
          cv::Vec3b(cv::saturate_cast<uchar>(shade), cv::saturate_cast<uchar>(shade * 0.8),
                    cv::saturate_cast<uchar>(shade * 0.55));
    }
  }
  return background;
}

}  // namespace

TestScene::TestScene(cv::Size size) : background_(MakeBackground(size)) {
  GAZED_THROW_UNLESS(size.width >= 16 && size.height >= 16, size.width << "x" << size.height);
}

cv::Mat TestScene::Render(double t) const {
  cv::Mat image = background_.clone();
  const double w = image.cols, h = image.rows, unit = std::min(w, h);

  const cv::Point disc(static_cast<int>(w * (0.5 + 0.35 * std::sin(2 * kPi * 0.2 * t))),
                       static_cast<int>(h * 0.3));
  cv::circle(image, disc, static_cast<int>(unit * 0.08), cv::Scalar(220, 30, 30), cv::FILLED,
             cv::LINE_AA);

  const double angle = 2 * kPi * 0.1 * t;
  const cv::Point2f square_centre(static_cast<float>(w * 0.5 + unit * 0.25 * std::cos(angle)),
                                  static_cast<float>(h * 0.6 + unit * 0.2 * std::sin(angle)));
  const float side = static_cast<float>(unit * 0.14);
  cv::rectangle(image, cv::Rect(cv::Point(square_centre - cv::Point2f(side, side) * 0.5f),
                                cv::Size(static_cast<int>(side), static_cast<int>(side))),
                cv::Scalar(30, 170, 60), cv::FILLED);

  const cv::RotatedRect bar(cv::Point2f(static_cast<float>(w * 0.8), static_cast<float>(h * 0.7)),
                            cv::Size2f(static_cast<float>(unit * 0.3), static_cast<float>(unit * 0.05)),
                            static_cast<float>(90.0 * t));
  cv::Point2f corners[4];
  bar.points(corners);
  std::vector<cv::Point> polygon(corners, corners + 4);
  cv::fillConvexPoly(image, polygon, cv::Scalar(40, 60, 200), cv::LINE_AA);

  const double bounce = std::abs(std::sin(2 * kPi * 0.5 * t));
  const cv::Point ball(static_cast<int>(w * 0.2), static_cast<int>(h * (0.9 - 0.5 * bounce)));
  cv::circle(image, ball, static_cast<int>(unit * 0.06), cv::Scalar(235, 210, 40), cv::FILLED,
             cv::LINE_AA);
  return image;
}

}  // namespace gazed
