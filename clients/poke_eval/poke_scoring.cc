#include "clients/poke_eval/poke_scoring.h"

#include <chrono>
#include <cstdlib>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "segmentation/manipulator_segmentation.h"
#include "segmentation/poke_strip.h"

namespace gazed::poke_eval {
namespace {

cv::Rect Centred(cv::Size image, int side) {
  return cv::Rect(image.width / 2 - side / 2, image.height / 2 - side / 2, side, side) & cv::Rect({}, image);
}

cv::Mat GrabCutMask(const cv::Mat& rgb, const cv::Rect& box) {
  cv::Mat labels, background_model, foreground_model, bgr;
  cv::cvtColor(rgb, bgr, cv::COLOR_RGB2BGR);
  cv::grabCut(bgr, labels, box, background_model, foreground_model, 5, cv::GC_INIT_WITH_RECT);
  return (labels == cv::GC_FGD) | (labels == cv::GC_PR_FGD);
}

}  // namespace

PokeScore ScorePoke(const RecordedPoke& poke, const ScoringOptions& options) {
  PokeScore score;
  score.truth_contact = poke.truth_contact;
  const int frames = static_cast<int>(poke.rgb.size());
  const cv::Size size = poke.rgb.front().size();
  if (poke.truth_contact >= 1) {
    const cv::Mat truth = poke.truth_ids[static_cast<size_t>(poke.truth_contact - 1)] == poke.target_id;
    const auto start = std::chrono::steady_clock::now();
    const cv::Mat mask = GrabCutMask(poke.rgb[static_cast<size_t>(poke.truth_contact - 1)], Centred(size, options.grabcut_box_px));
    score.grabcut_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    score.grabcut_iou = segmentation::MaskIoU(mask, truth);
  }

  segmentation::PokeWatcher watcher(options.watch);
  std::optional<segmentation::PokeWatchResult> watched;
  double segment_ms = 0;
  for (int f = 0; f < frames && !watcher.done(); ++f) {  // a refused cut's result stands unless a later contact's does
    const auto start = std::chrono::steady_clock::now();
    if (auto result = watcher.Add(poke.rgb[static_cast<size_t>(f)])) {
      watched = std::move(result);
      segment_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    }
  }
  score.found_contact = watched ? watched->contact_frame : -1;
  score.contact_right = score.found_contact >= 0 && poke.truth_contact >= 0 &&
                        std::abs(score.found_contact - poke.truth_contact) <= options.contact_tolerance_frames;
  if (!watched) {
    score.failure = "no contact";
    return score;
  }
  const auto c = static_cast<size_t>(score.found_contact);
  score.segment_ms = segment_ms;  // the frame after contact: its motion, then the object's mask
  const segmentation::PokeSegmentation& s = watched->object;
  score.strip = segmentation::DrawPokeStrip(poke.rgb[c], s.object_evidence, s.arm_evidence, s.mask);
  const segmentation::ManipulatorSegmentation manipulator =
      segmentation::SegmentManipulator(watched->frames_before, options.watch.segmentation);
  if (!manipulator.mask.empty()) score.manipulator_iou = segmentation::MaskIoU(manipulator.mask, poke.truth_ids[c - 1] == poke.arm_id);
  const cv::Mat target = poke.truth_ids[c] == poke.target_id;
  if (cv::countNonZero(target) < 0.5 * cv::countNonZero(poke.truth_ids[c - 1] == poke.target_id)) {
    score.failure = "out of view";
  } else if (!s.refused.empty()) {
    score.failure = "refused: " + s.refused;
  }
  if (s.mask.empty()) return score;
  score.contact_rgb = poke.rgb[c];
  score.mask = s.mask;
  score.active_iou = segmentation::MaskIoU(s.mask, target);
  score.arm_fraction = static_cast<double>(cv::countNonZero(s.mask & (poke.truth_ids[c] == poke.arm_id))) /
                       cv::countNonZero(s.mask);
  if (score.failure.empty() && score.arm_fraction > 0.1) score.failure = "arm in mask";
  score.features = segmentation::DescribeRegion(s.mask, poke.rgb[c]);
  return score;
}

}  // namespace gazed::poke_eval
