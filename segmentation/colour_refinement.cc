#include "segmentation/colour_refinement.h"

#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "common/option_checks.h"

namespace gazed::segmentation {
namespace {

cv::Mat Disc(int radius) { return cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * radius + 1, 2 * radius + 1}); }

}  // namespace

bool ColourRefinementOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.InRange("iterations", iterations, 0, 10);
  check.InRange("margin_px", margin_px, 1, 32);
  check.InRange("core_px", core_px, 0, 16);
  return check.Done(error);
}

cv::Mat RefineByColour(const cv::Mat& figure, const cv::Mat& rgb, const cv::Mat& ground,
                       const ColourRefinementOptions& options) {
  if (std::string error; !options.IsValid(&error)) throw std::invalid_argument("colour refinement options: " + error);
  if (figure.type() != CV_8UC1 || rgb.type() != CV_8UC3 || figure.size() != rgb.size() ||
      (!ground.empty() && (ground.type() != CV_8UC1 || ground.size() != figure.size()))) {
    throw std::invalid_argument("RefineByColour: figure and ground must be CV_8UC1 and rgb CV_8UC3, all of one size");
  }
  if (options.iterations == 0 || cv::countNonZero(figure) == 0) return figure.clone();
  cv::Mat labels(figure.size(), CV_8UC1, cv::Scalar(cv::GC_BGD)), grown, core;
  cv::dilate(figure, grown, Disc(options.margin_px));
  labels.setTo(cv::GC_PR_BGD, grown);
  labels.setTo(cv::GC_PR_FGD, figure);
  cv::erode(figure, core, Disc(options.core_px));
  labels.setTo(cv::GC_FGD, core);
  if (!ground.empty()) labels.setTo(cv::GC_BGD, ground & ~figure);
  // GrabCut's colour models treat the three channels alike, so RGB needs no conversion.
  cv::Mat background_model, foreground_model;
  cv::grabCut(rgb, labels, cv::Rect(), background_model, foreground_model, options.iterations, cv::GC_INIT_WITH_MASK);
  return (labels == cv::GC_FGD) | (labels == cv::GC_PR_FGD);
}

}  // namespace gazed::segmentation
