#include "headpose/face_cascade.h"

#include <limits>
#include <stdexcept>
#include <vector>

namespace gazed::headpose {

FaceCascade::FaceCascade(const std::string& path) {
  if (!path.empty() && !cascade_.load(path))
    throw std::invalid_argument("FrontalDetector: cannot load the cascade '" + path +
                                "' (install opencv-data, or leave cascade_path empty for symmetry only)");
}

std::optional<cv::Rect> FaceCascade::Find(const cv::Mat& gray, int min_side, const cv::Point2f& near) {
  if (cascade_.empty()) return std::nullopt;
  std::vector<cv::Rect> faces;
  cascade_.detectMultiScale(gray, faces, 1.1, 3, 0, cv::Size(min_side, min_side));
  std::optional<cv::Rect> best;
  double best_d = std::numeric_limits<double>::infinity();
  for (const cv::Rect& f : faces) {
    const cv::Point2f d = cv::Point2f(static_cast<float>(f.x + f.width / 2.0), static_cast<float>(f.y + f.height / 2.0)) - near;
    if (d.dot(d) < best_d) best_d = d.dot(d), best = f;
  }
  return best;
}

cv::RotatedRect OutlineFromFaceBox(const cv::Rect& box) {
  const float w = static_cast<float>(box.width);
  return {cv::Point2f(static_cast<float>(box.x) + w / 2, static_cast<float>(box.y) + 0.45f * w),
          cv::Size2f(kOutlinePerBox * w, kOutlinePerBox * 1.27f * w), 0};
}

}  // namespace gazed::headpose
