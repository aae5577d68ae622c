#include "segmentation/contact_detector.h"

#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "common/option_checks.h"
#include "segmentation/motion_alignment.h"

namespace gazed::segmentation {
namespace {

cv::Mat Grown(const cv::Mat& bins, int by) {
  cv::Mat out;
  cv::dilate(bins, out, cv::getStructuringElement(cv::MORPH_RECT, {2 * by + 1, 2 * by + 1}));
  return out;
}

}  // namespace

bool ContactOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.Positive("significance", significance);
  check.InRange("bin_px", bin_px, 2, 64);
  check.Require(bin_fraction > 0 && bin_fraction <= 1, "bin_fraction", bin_fraction, "in (0, 1]");
  check.InRange("arm_reach_bins", arm_reach_bins, 0, 16);
  check.Require(spread_bins > arm_reach_bins && spread_bins <= 64, "spread_bins", spread_bins,
                "in (arm_reach_bins " + OptionChecks::Text(arm_reach_bins) + ", 64]");
  check.AtLeast("min_new_bins", min_new_bins, 1);
  return check.Done(error);
}

ContactDetector::ContactDetector(const ContactOptions& options) : options_(options) {
  if (std::string error; !options.IsValid(&error)) throw std::invalid_argument("contact options: " + error);
}

cv::Mat ContactDetector::ArmReach() const {
  if (earlier_.empty() || cv::countNonZero(earlier_) == 0) return Grown(moving_, options_.arm_reach_bins);
  const cv::Point velocity = BestTranslation(earlier_, moving_, options_.arm_reach_bins);
  return moving_ | Translated(moving_, velocity);
}

std::optional<Contact> ContactDetector::Update(const cv::Mat& significance, const cv::Rect& near) {
  if (significance.empty() || significance.type() != CV_32FC1) {
    throw std::invalid_argument("ContactDetector::Update: needs a non-empty CV_32FC1 motion map");
  }
  cv::Mat motion, share, moving;
  cv::threshold(significance, motion, options_.significance, 1.0, cv::THRESH_BINARY);
  const cv::Size bins((significance.cols + options_.bin_px - 1) / options_.bin_px,
                      (significance.rows + options_.bin_px - 1) / options_.bin_px);
  cv::resize(motion, share, bins, 0, 0, cv::INTER_AREA);
  cv::compare(share, options_.bin_fraction, moving, cv::CMP_GT);

  std::optional<Contact> contact;
  if (!moving_.empty() && moving_.size() == moving.size() && cv::countNonZero(moving_) > 0) {
    const cv::Mat fresh = moving & ~ArmReach() & Grown(moving_, options_.spread_bins);
    int count = 0;
    bool meets = near.empty();
    cv::Rect box;
    for (int y = 0; y < moving.rows; ++y) {
      for (int x = 0; x < moving.cols; ++x) {
        if (!fresh.at<uchar>(y, x)) continue;
        const cv::Rect bin(x * options_.bin_px, y * options_.bin_px, options_.bin_px, options_.bin_px);
        box = count++ == 0 ? bin : (box | bin);
        meets = meets || (bin & near).area() > 0;
      }
    }
    if (count >= options_.min_new_bins && meets) {
      contact = Contact{box, {box.x + box.width / 2.f, box.y + box.height / 2.f}, count};
    }
  }
  earlier_ = moving_;
  moving_ = moving;
  return contact;
}

}  // namespace gazed::segmentation
