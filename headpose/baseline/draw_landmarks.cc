#include "headpose/baseline/draw_landmarks.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "headpose/baseline/generic_face.h"

namespace gazed::headpose {

void DrawLandmarks(cv::Mat& rgb, const LandmarkPose& pose) {
  if (pose.landmarks.empty()) return;
  const cv::Scalar colour = pose.found ? cv::Scalar(0, 220, 0) : cv::Scalar(220, 0, 0);
  const int thickness = std::max(1, pose.face_box.width / 100);
  cv::rectangle(rgb, pose.face_box, colour, thickness);
  for (const cv::Point2f& p : pose.landmarks) cv::circle(rgb, p, thickness, colour, cv::FILLED);
  for (const GenericFacePoint& g : kGenericFace) {
    cv::circle(rgb, pose.landmarks[static_cast<size_t>(g.landmark)], 2 * thickness, cv::Scalar(255, 200, 0), thickness);
  }
}

}  // namespace gazed::headpose
