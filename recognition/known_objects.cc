#include "recognition/known_objects.h"

#include <opencv2/core.hpp>

namespace gazed::recognition {

KnownObjects::KnownObjects(const OrientationCatalog& catalog, const OrientationCatalog& steered,
                           const EnrolmentOptions& options)
    : filter_(catalog, steered), enrolment_(filter_, options) {}

std::optional<Detection> KnownObjects::At(const std::vector<Detection>& found, cv::Point px, int within_px) {
  // The nearest mask wins, not the best detection near: a fixation on one object beside another
  // belongs to the one under it. Ties go to the better detection (found is best first).
  const Detection* nearest = nullptr;
  int nearest_d2 = within_px * within_px * 2 + 1;
  for (const Detection& d : found) {
    const cv::Rect near = cv::Rect(px.x - within_px, px.y - within_px, 2 * within_px + 1, 2 * within_px + 1) &
                          cv::Rect(0, 0, d.mask.cols, d.mask.rows);
    for (int y = near.y; y < near.y + near.height; ++y) {
      const uchar* row = d.mask.ptr<uchar>(y);
      for (int x = near.x; x < near.x + near.width; ++x) {
        const int d2 = (x - px.x) * (x - px.x) + (y - px.y) * (y - px.y);
        if (row[x] != 0 && d2 < nearest_d2) {
          nearest = &d;
          nearest_d2 = d2;
        }
      }
    }
  }
  if (nearest == nullptr) return std::nullopt;
  return *nearest;
}

}  // namespace gazed::recognition
