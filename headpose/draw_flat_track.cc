#include "headpose/draw_flat_track.h"

#include <cstdio>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

namespace gazed::headpose {
namespace {

cv::Point Project(const FlatTrackState& st, const Eigen::Vector3d& x) {
  return cv::Point(static_cast<int>(st.principal_point.x + st.focal_px * x.x() / x.z()),
                   static_cast<int>(st.principal_point.y + st.focal_px * x.y() / x.z()));
}

}  // namespace

void DrawFlatTrack(cv::Mat& rgb, const FlatTrackState& state) {
  const HeadPoseEstimate& e = state.estimate;
  if (!e.tracked) return;
  cv::ellipse(rgb, state.outline, cv::Scalar(0, 255, 0), 1, cv::LINE_AA);
  for (const auto& h : state.probe_hits) cv::drawMarker(rgb, h, cv::Scalar(0, 160, 0), cv::MARKER_CROSS, 3);
  for (const auto& n : state.mesh) {
    const cv::Scalar colour = !n.has_surface ? cv::Scalar(160, 160, 160)
                              : n.s.x < 0    ? cv::Scalar(0, 80, 255)
                                             : cv::Scalar(255, 80, 0);
    cv::circle(rgb, n.p, 1, colour, cv::FILLED);
  }
  if (e.oriented)
    cv::circle(rgb, state.region_centre, static_cast<int>(state.region_radius), cv::Scalar(255, 255, 0), 1,
               cv::LINE_AA);
  if (!state.face_box.empty()) {
    std::vector<cv::Point> box(state.face_box.begin(), state.face_box.end());
    cv::polylines(rgb, box, true, cv::Scalar(0, 160, 255), 1, cv::LINE_AA);
  }
  if (state.eyes.found) {
    const cv::Scalar colour = state.frontal.frontal ? cv::Scalar(255, 0, 255) : cv::Scalar(0, 255, 255);
    cv::circle(rgb, state.eyes.left, 3, colour, 1, cv::LINE_AA);
    cv::circle(rgb, state.eyes.right, 3, colour, 1, cv::LINE_AA);
  }
  if (!e.oriented) return;
  const Eigen::Matrix3d r = RotationFromEuler(e.euler);
  const cv::Point origin = Project(state, e.position);
  const cv::Scalar colours[] = {cv::Scalar(255, 0, 0), cv::Scalar(0, 255, 0), cv::Scalar(0, 0, 255)};
  const Eigen::Vector3d axes[] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(), -Eigen::Vector3d::UnitZ()};
  for (int i = 0; i < 3; ++i)
    cv::arrowedLine(rgb, origin, Project(state, e.position + 1.6 * (r * axes[i])), colours[i], 2, cv::LINE_AA, 0,
                    0.15);
  char text[96];
  std::snprintf(text, sizeof text, "yaw %+.0f pitch %+.0f roll %+.0f  c %.2f", e.euler.yaw, e.euler.pitch,
                e.euler.roll, e.confidence);
  cv::putText(rgb, text, {4, 14}, cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}

}  // namespace gazed::headpose
