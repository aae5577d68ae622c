#include "segmentation/poke_segmentation.h"

#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "common/option_checks.h"
#include "segmentation/motion_alignment.h"

namespace gazed::segmentation {
namespace {

cv::Mat Moving(const cv::Mat& significance, double threshold) {
  cv::Mat moving;
  cv::compare(significance, threshold, moving, cv::CMP_GT);
  return moving;
}

cv::Mat ConvexHullOf(const cv::Mat& region) {
  std::vector<cv::Point> points, hull;
  cv::findNonZero(region, points);
  cv::Mat filled = region.clone();
  if (points.empty()) return filled;
  cv::convexHull(points, hull);
  cv::fillConvexPoly(filled, hull, cv::Scalar(255));
  return filled;
}

cv::Mat Dilated(const cv::Mat& m, int px) {
  if (px <= 0) return m.clone();
  cv::Mat out;
  cv::dilate(m, out, cv::getStructuringElement(cv::MORPH_ELLIPSE, {2 * px + 1, 2 * px + 1}));
  return out;
}

}  // namespace

cv::Mat TextureStrength(const cv::Mat& rgb) {
  cv::Mat grey, eigen, strength;
  cv::cvtColor(rgb, grey, cv::COLOR_RGB2GRAY);
  cv::cornerMinEigenVal(grey, eigen, 3);
  cv::sqrt(cv::max(eigen, 0), strength);
  return strength;
}

cv::Mat StillTextureAllegiance(const cv::Mat& rgb, const cv::Mat& moving, const PokeSegmentationOptions& o) {
  const cv::Mat texture = TextureStrength(rgb);
  cv::Mat weight = texture * o.texture_weight;
  weight.setTo(0, texture < o.min_texture);
  weight.setTo(0, moving);
  return weight;
}

bool PokeSegmentationOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.Positive("significance", significance);
  check.InRange("max_shift_px", max_shift_px, 0, 64);
  check.InRange("arm_margin_px", arm_margin_px, 0, 32);
  check.InRange("arm_track_px", arm_track_px, 0, 32);
  check.Positive("object_weight", object_weight);
  check.AtLeast("texture_weight", texture_weight, 0.0f);
  check.AtLeast("min_texture", min_texture, 0.0);
  check.InRange("roi_margin_px", roi_margin_px, 1, 256);
  check.Nested("refine", refine);
  check.AtLeast("min_area_px", min_area_px, 1);
  check.Require(max_area_fraction > 0 && max_area_fraction <= 1, "max_area_fraction", max_area_fraction, "in (0, 1]");
  check.Nested("cut", cut);
  return check.Done(error);
}

cv::Mat LargestSeededRegion(const cv::Mat& figure, const cv::Mat& seeds) {
  cv::Mat labels;
  const int count = cv::connectedComponents(figure, labels, 8, CV_32S);
  std::vector<int> seeded(static_cast<size_t>(count), 0);
  for (int y = 0; y < figure.rows; ++y) {
    for (int x = 0; x < figure.cols; ++x) {
      const int label = labels.at<int>(y, x);
      if (label > 0 && seeds.at<uchar>(y, x)) ++seeded[static_cast<size_t>(label)];
    }
  }
  int best = 0;
  for (int label = 1; label < count; ++label) {
    if (seeded[static_cast<size_t>(label)] > seeded[static_cast<size_t>(best)]) best = label;
  }
  cv::Mat region = cv::Mat::zeros(figure.size(), CV_8UC1);
  if (best == 0) return region;
  region.setTo(255, labels == best);
  std::vector<std::vector<cv::Point>> outline;
  cv::findContours(region, outline, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  cv::drawContours(region, outline, -1, cv::Scalar(255), cv::FILLED);
  return region;
}

PokeSegmentation SegmentPoke(const PokeMotion& motion, const PokeSegmentationOptions& options) {
  if (std::string error; !options.IsValid(&error)) throw std::invalid_argument("poke segmentation options: " + error);
  if (motion.before.size() < 2 || motion.after.empty()) {
    throw std::invalid_argument("SegmentPoke: needs the motion of two frames before contact and one after");
  }
  if (motion.still_rgb.type() != CV_8UC3 || motion.contact_rgb.type() != CV_8UC3 ||
      motion.contact_rgb.size() != motion.still_rgb.size()) {
    throw std::invalid_argument("SegmentPoke: still_rgb and contact_rgb must be CV_8UC3 RGB of one size");
  }
  const auto moving = [&](const cv::Mat& m) {
    if (m.type() != CV_32FC1 || m.size() != motion.still_rgb.size()) {
      throw std::invalid_argument("SegmentPoke: the motion maps must be CV_32FC1 and the size of still_rgb");
    }
    return Moving(m, options.significance);
  };
  PokeSegmentation out;
  const cv::Mat earlier = moving(motion.before[motion.before.size() - 2]), last = moving(motion.before.back());
  out.arm_velocity = BestTranslation(earlier, last, options.max_shift_px);
  // The arm just before contact is the motion there that its motion a frame earlier, carried
  // on, reaches: what else moved then is the object starting to give way, or noise.
  const cv::Mat arm = last & Dilated(earlier | Translated(earlier, out.arm_velocity), options.arm_track_px);
  cv::Mat changed = moving(motion.after[0]);
  if (motion.after.size() > 1) {
    const cv::Mat next = moving(motion.after[1]);
    out.after_shift = BestTranslation(next, changed, options.max_shift_px);
    changed |= Translated(next, out.after_shift);
  }
  out.arm_evidence = Dilated(arm | Translated(arm, out.arm_velocity), options.arm_margin_px);
  out.object_evidence = changed & ~out.arm_evidence;
  if (cv::countNonZero(out.object_evidence) < options.min_area_px / 4 + 1) {
    out.refused = "no motion after contact but the arm's: the poke did not move anything";
    return out;
  }

  const cv::Rect image(0, 0, last.cols, last.rows);
  const cv::Rect evidence = cv::boundingRect(out.object_evidence);
  const int m = options.roi_margin_px;
  const cv::Rect roi = cv::Rect(evidence.x - m, evidence.y - m, evidence.width + 2 * m, evidence.height + 2 * m) & image;
  cv::Mat foreground = cv::Mat::zeros(roi.size(), CV_32FC1);
  foreground.setTo(options.object_weight, out.object_evidence(roi));
  cv::Mat background = StillTextureAllegiance(motion.still_rgb(roi), (changed | last)(roi), options);
  background.setTo(kCertain, out.arm_evidence(roi));
  const cv::Mat figure = MinCutFigureGround(foreground, background, options.cut);

  cv::Mat mask = cv::Mat::zeros(last.size(), CV_8UC1);
  const cv::Mat seeds = out.object_evidence(roi);
  cv::Mat region = LargestSeededRegion(figure, seeds);
  region = LargestSeededRegion(RefineByColour(region, motion.contact_rgb(roi), out.arm_evidence(roi), options.refine), seeds);
  if (options.convex) region = ConvexHullOf(region);
  region.copyTo(mask(roi));
  const int area = cv::countNonZero(mask);
  const cv::Rect box = cv::boundingRect(mask);
  if (area < options.min_area_px) {
    out.refused = "the moving region is too small to be an object (" + std::to_string(area) + " px)";
  } else if (area > options.max_area_fraction * image.area()) {
    out.refused = "the moving region covers too much of the view to separate (" + std::to_string(area) + " px)";
  } else if (box.x == 0 || box.y == 0 || box.br().x == image.width || box.br().y == image.height) {
    out.refused = "the object runs off the edge of the view";
  } else {
    out.mask = mask;
  }
  return out;
}

}  // namespace gazed::segmentation
