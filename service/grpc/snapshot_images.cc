#include "service/grpc/snapshot_images.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace gazed {
namespace {

constexpr int kBoxHalfPx = 12;  // about the tracker's 21 px template, with a margin
const cv::Scalar kMarkRgb(255, 255, 0);   // yellow: seen on the scene's colours and on skin
const cv::Scalar kShadowRgb(0, 0, 0);

// `text` with a dark outline, so it reads on any background; clipped into the image.
void Label(cv::Mat& image, const std::string& text, cv::Point at) {
  constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
  constexpr double kScale = 0.4;
  int baseline = 0;
  const cv::Size size = cv::getTextSize(text, kFont, kScale, 1, &baseline);
  at.x = std::clamp(at.x, 2, std::max(2, image.cols - size.width - 2));
  at.y = std::clamp(at.y, size.height + 2, std::max(size.height + 2, image.rows - baseline - 2));
  cv::putText(image, text, at, kFont, kScale, kShadowRgb, 3, cv::LINE_AA);
  cv::putText(image, text, at, kFont, kScale, kMarkRgb, 1, cv::LINE_AA);
}

}  // namespace

cv::Mat MarkTarget(const GazeView& view) {
  cv::Mat image = view.left_rgb.clone();
  const tracking::TrackerState state = view.tracker_state;
  const std::string id = view.target.empty() ? "target" : view.target;
  if (tracking::FollowsTarget(state)) {
    const cv::Point centre(cvRound(view.target_px.x), cvRound(view.target_px.y));
    const cv::Point half(kBoxHalfPx, kBoxHalfPx);
    cv::rectangle(image, centre - half, centre + half, kMarkRgb, 1);
    cv::drawMarker(image, centre, kMarkRgb, cv::MARKER_CROSS, kBoxHalfPx, 1);
    Label(image, id + " " + tracking::TrackerStateName(state), centre + cv::Point(-kBoxHalfPx, -kBoxHalfPx - 4));
  } else if (state == tracking::TrackerState::kLost) {
    Label(image, id + " lost", cv::Point(4, 14));
  } else {
    Label(image, "no target", cv::Point(4, 14));
  }
  return image;
}

cv::Mat MarkSightings(const cv::Mat& rgb, const RecognitionResult& result) {
  cv::Mat image = rgb.clone();
  for (const ObjectSighting& s : result.sightings) {
    cv::rectangle(image, s.box, kMarkRgb, 1);
    cv::drawMarker(image, s.centre, kMarkRgb, cv::MARKER_CROSS, 8, 1);
    char confidence[16];
    std::snprintf(confidence, sizeof(confidence), " %.2f", s.confidence);
    Label(image, ObjectId(s.object) + confidence, s.box.tl() + cv::Point(0, -4));
  }
  if (result.sightings.empty()) Label(image, "no known object", cv::Point(4, 14));
  return image;
}

}  // namespace gazed
