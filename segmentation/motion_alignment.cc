#include "segmentation/motion_alignment.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

namespace gazed::segmentation {
namespace {

// Moving pixels `from` and `to` share when `from` moves by `shift`.
int Overlap(const cv::Mat& from, const cv::Mat& to, cv::Point shift) {
  const cv::Rect image(0, 0, to.cols, to.rows);
  const cv::Rect in_to = image & (image + shift);
  if (in_to.empty()) return 0;
  cv::Mat both;
  cv::bitwise_and(from(in_to - shift), to(in_to), both);
  return cv::countNonZero(both);
}

cv::Point Search(const cv::Mat& from, const cv::Mat& to, cv::Point centre, int radius) {
  cv::Point best = centre;
  int best_overlap = Overlap(from, to, centre);
  for (int dy = -radius; dy <= radius; ++dy) {
    for (int dx = -radius; dx <= radius; ++dx) {
      const cv::Point shift = centre + cv::Point(dx, dy);
      const int overlap = Overlap(from, to, shift);
      const bool shorter = std::abs(shift.x) + std::abs(shift.y) < std::abs(best.x) + std::abs(best.y);
      if (overlap > best_overlap || (overlap == best_overlap && shorter)) {
        best = shift;
        best_overlap = overlap;
      }
    }
  }
  return best;
}

}  // namespace

cv::Point BestTranslation(const cv::Mat& from, const cv::Mat& to, int max_shift) {
  if (from.type() != CV_8UC1 || to.type() != CV_8UC1 || from.size() != to.size() || from.empty()) {
    throw std::invalid_argument("BestTranslation: needs two non-empty CV_8UC1 maps of one size");
  }
  if (max_shift < 0) throw std::invalid_argument("BestTranslation: max_shift " + std::to_string(max_shift) + " is not >= 0");
  cv::Mat from_half, to_half;
  cv::resize(from, from_half, {}, 0.5, 0.5, cv::INTER_AREA);
  cv::resize(to, to_half, {}, 0.5, 0.5, cv::INTER_AREA);
  const cv::Point coarse = Search(from_half, to_half, {0, 0}, (max_shift + 1) / 2);
  const cv::Point fine = Search(from, to, coarse * 2, 1);
  return {std::clamp(fine.x, -max_shift, max_shift), std::clamp(fine.y, -max_shift, max_shift)};
}

cv::Mat Translated(const cv::Mat& m, cv::Point shift) {
  cv::Mat out = cv::Mat::zeros(m.size(), m.type());
  const cv::Rect image(0, 0, m.cols, m.rows);
  const cv::Rect target = image & (image + shift);
  if (!target.empty()) m(target - shift).copyTo(out(target));
  return out;
}

}  // namespace gazed::segmentation
