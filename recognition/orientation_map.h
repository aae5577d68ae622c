#pragma once

#include <opencv2/core/mat.hpp>

namespace gazed::recognition {

/// Orientation at every pixel of an image (thesis figure 4-1).
struct OrientationMap {
  cv::Mat angle;     ///< CV_32FC1, radians in [0, pi) from +x towards +y (image axes); 0 where none
  cv::Mat strength;  ///< CV_32FC1, >= 0, 0 where there is no orientation; its scale is the filter's
};

/// The angle between two orientations, radians in [0, pi/2]: a and a + pi are one.
double OrientationDifference(double a, double b);

}  // namespace gazed::recognition
