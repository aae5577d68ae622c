#include "segmentation/apparent_motion.h"

#include <stdexcept>
#include <vector>

#include <opencv2/core.hpp>

#include "common/option_checks.h"

namespace gazed::segmentation {

bool ApparentMotionOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.InRange("history_frames", history_frames, 2, 100);
  check.Positive("min_sigma", min_sigma);
  return check.Done(error);
}

ApparentMotion::ApparentMotion(const ApparentMotionOptions& options) : options_(options) {
  if (std::string error; !options.IsValid(&error)) throw std::invalid_argument("apparent motion options: " + error);
}

void ApparentMotion::Reset() {
  frames_.clear();
  sum_.release();
  sum_sq_.release();
}

void ApparentMotion::Check(const cv::Mat& rgb) const {
  if (rgb.empty() || rgb.type() != CV_8UC3) {
    throw std::invalid_argument("ApparentMotion: needs a non-empty CV_8UC3 RGB image, got type " +
                                std::to_string(rgb.type()));
  }
  if (!frames_.empty() && frames_.front().size() != rgb.size()) {
    throw std::invalid_argument("ApparentMotion: the image size changed; Reset() first");
  }
}

cv::Mat ApparentMotion::Update(const cv::Mat& rgb) {
  Check(rgb);
  cv::Mat frame;
  rgb.convertTo(frame, CV_64FC3);
  cv::Mat significance = Significance(frame);
  Learn(frame);
  return significance;
}

cv::Mat ApparentMotion::Significance(const cv::Mat& frame) const {
  cv::Mat significance = cv::Mat::zeros(frame.size(), CV_32FC1);
  if (frames_.size() < 2) return significance;
  const double n = static_cast<double>(frames_.size());
  const cv::Mat mean = sum_ / n;
  cv::Mat variance = sum_sq_ / n - mean.mul(mean);
  variance = cv::max(variance, options_.min_sigma * options_.min_sigma);
  cv::Mat sigma;
  cv::sqrt(variance, sigma);
  std::vector<cv::Mat> channels;
  cv::split(cv::abs(frame - mean) / sigma, channels);
  const cv::Mat largest = cv::max(cv::max(channels[0], channels[1]), channels[2]);
  largest.convertTo(significance, CV_32FC1);
  return significance;
}

void ApparentMotion::Learn(const cv::Mat& frame) {
  if (frames_.empty()) {
    sum_ = cv::Mat::zeros(frame.size(), CV_64FC3);
    sum_sq_ = cv::Mat::zeros(frame.size(), CV_64FC3);
  }
  sum_ += frame;
  sum_sq_ += frame.mul(frame);
  frames_.push_back(frame);
  if (static_cast<int>(frames_.size()) > options_.history_frames) {
    const cv::Mat& oldest = frames_.front();
    sum_ -= oldest;
    sum_sq_ -= oldest.mul(oldest);
    frames_.pop_front();
  }
}

}  // namespace gazed::segmentation
