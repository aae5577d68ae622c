#include "headpose/baseline/draw_landmarks.h"

#include <algorithm>
#include <opencv2/imgproc.hpp>

#include "headpose/baseline/generic_face.h"

namespace gazed::headpose {

void DrawLandmarks(cv::Mat& bgr, const LandmarkPose& pose) {
  if (pose.landmarks.empty()) return;
  const cv::Scalar colour = pose.found ? cv::Scalar(0, 220, 0) : cv::Scalar(0, 0, 220);
  const int thickness = std::max(1, pose.face_box.width / 100);
  cv::rectangle(bgr, pose.face_box, colour, thickness);
  for (const cv::Point2f& p : pose.landmarks) cv::circle(bgr, p, thickness, colour, cv::FILLED);
  for (const GenericFacePoint& g : kGenericFace) {
    cv::circle(bgr, pose.landmarks[static_cast<size_t>(g.landmark)], 2 * thickness, cv::Scalar(0, 200, 255), thickness);
  }
}

}  // namespace gazed::headpose
