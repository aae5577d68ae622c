#include "segmentation/manipulator_segmentation.h"

#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "segmentation/min_cut.h"
#include "segmentation/motion_alignment.h"

namespace gazed::segmentation {
namespace {

// Where successive frames differ by more than `threshold` grey levels in any channel.
cv::Mat Differs(const cv::Mat& a, const cv::Mat& b, double threshold) {
  cv::Mat difference, largest;
  cv::absdiff(a, b, difference);
  std::vector<cv::Mat> channels;
  cv::split(difference, channels);
  largest = cv::max(cv::max(channels[0], channels[1]), channels[2]);
  return largest > threshold;
}

}  // namespace

ManipulatorSegmentation SegmentManipulator(const std::vector<cv::Mat>& frames, const PokeSegmentationOptions& options,
                                           double min_sigma) {
  if (std::string error; !options.IsValid(&error)) throw std::invalid_argument("manipulator options: " + error);
  if (frames.size() < 3) throw std::invalid_argument("SegmentManipulator: needs at least three frames before contact");
  for (const cv::Mat& f : frames) {
    if (f.type() != CV_8UC3 || f.size() != frames.back().size()) {
      throw std::invalid_argument("SegmentManipulator: the frames must be CV_8UC3 RGB of one size");
    }
  }
  const double threshold = options.significance * min_sigma;
  const size_t n = frames.size();
  const cv::Mat last = Differs(frames[n - 1], frames[n - 2], threshold);
  const cv::Mat previous = Differs(frames[n - 2], frames[n - 3], threshold);
  ManipulatorSegmentation out;
  out.velocity_px = BestTranslation(previous, last, options.max_shift_px);
  // Moving now where the motion of the frame before, carried on at that velocity, lands.
  const cv::Mat seeds = last & Translated(previous, out.velocity_px);
  if (cv::countNonZero(seeds) < options.min_area_px / 4 + 1) {
    out.refused = "nothing moved at a steady velocity before contact";
    return out;
  }
  cv::Mat foreground = cv::Mat::zeros(last.size(), CV_32FC1);
  foreground.setTo(options.object_weight, seeds);
  cv::Mat background = StillTextureAllegiance(frames.back(), last | previous, options);
  // On plain ground, with no texture and no border to anchor it, nothing would stop the
  // figure filling the view: pixels well away from any motion lean a little to the ground,
  // less than the perimeter across an arm's width costs, so the arm's plain middle (which
  // does not change from frame to frame) is still enclosed.
  constexpr float kStillAllegiance = 1.0f;
  cv::Mat far_from_motion;
  cv::dilate(last | previous, far_from_motion, cv::Mat(), cv::Point(-1, -1), options.max_shift_px);
  const cv::Mat leaning = cv::max(background, kStillAllegiance);
  leaning.copyTo(background, far_from_motion == 0);
  MinCutOptions cut = options.cut;
  cut.border_is_background = false;  // the arm comes in from the edge of the view
  const cv::Mat figure = MinCutFigureGround(foreground, background, cut);
  const cv::Mat region = LargestSeededRegion(figure, seeds);
  const int area = cv::countNonZero(region);
  if (area < options.min_area_px) {
    out.refused = "the region moving with the manipulator is too small (" + std::to_string(area) + " px)";
  } else {
    out.mask = region;
  }
  return out;
}

}  // namespace gazed::segmentation
