#include "recognition/known_objects.h"

namespace gazed::recognition {

KnownObjects::KnownObjects(const OrientationCatalog& catalog, const EnrolmentOptions& options)
    : filter_(catalog), enrolment_(filter_, options) {}

std::optional<Detection> KnownObjects::At(const std::vector<Detection>& found, cv::Point px) {
  for (const Detection& d : found) {  // best first
    if (cv::Rect(0, 0, d.mask.cols, d.mask.rows).contains(px) && d.mask.at<uint8_t>(px) != 0) return d;
  }
  return std::nullopt;
}

}  // namespace gazed::recognition
