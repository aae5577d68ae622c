#include "segmentation/poke_strip.h"

#include <vector>

#include <opencv2/core.hpp>

namespace gazed::segmentation {

cv::Mat DrawPokeStrip(const cv::Mat& contact_rgb, const cv::Mat& object_evidence, const cv::Mat& arm_evidence,
                      const cv::Mat& mask) {
  cv::Mat evidence(contact_rgb.size(), CV_8UC3, cv::Scalar(0, 0, 0)), masked = contact_rgb * 0.3, strip;
  if (!object_evidence.empty()) evidence.setTo(cv::Scalar(255, 255, 255), object_evidence);
  if (!arm_evidence.empty()) evidence.setTo(cv::Scalar(255, 60, 60), arm_evidence);
  if (!mask.empty()) contact_rgb.copyTo(masked, mask);
  cv::hconcat(std::vector<cv::Mat>{contact_rgb, evidence, masked}, strip);
  return strip;
}

}  // namespace gazed::segmentation
