#include "recognition/known_objects.h"

#include <opencv2/core.hpp>

namespace gazed::recognition {

KnownObjects::KnownObjects(const OrientationCatalog& catalog, const EnrolmentOptions& options)
    : filter_(catalog), enrolment_(filter_, options) {}

std::optional<Detection> KnownObjects::At(const std::vector<Detection>& found, cv::Point px, int within_px) {
  for (const Detection& d : found) {  // best first
    const cv::Rect near = cv::Rect(px.x - within_px, px.y - within_px, 2 * within_px + 1, 2 * within_px + 1) &
                          cv::Rect(0, 0, d.mask.cols, d.mask.rows);
    if (!near.empty() && cv::countNonZero(d.mask(near)) > 0) return d;
  }
  return std::nullopt;
}

}  // namespace gazed::recognition
