#pragma once

#include <string>

#include <opencv2/core/mat.hpp>

#include "clients/poke_eval/poke_recording.h"
#include "segmentation/poke_watcher.h"
#include "segmentation/region_features.h"

namespace gazed::poke_eval {

struct ScoringOptions {
  segmentation::PokeWatchOptions watch;  ///< as the service watches its pokes
  /// GrabCut's box, centred on the fixation: what a user without poking would draw, px.
  int grabcut_box_px = 96;
  int contact_tolerance_frames = 2;  ///< a detection this near the truth is right
};

/// What one recorded poke scored. The truth is read only here.
struct PokeScore {
  int found_contact = -1;  ///< first frame the detector called a contact; -1 if none
  int truth_contact = -1;
  bool contact_right = false;  ///< found within the tolerance of the truth
  double active_iou = 0;       ///< of the active mask against the target at the found contact
  double grabcut_iou = 0;      ///< of GrabCut on the frame before the true contact
  double arm_fraction = 0;     ///< of the active mask that is the poking arm
  /// Of the manipulator's mask (SegmentManipulator) against the poking arm or hand on the
  /// frame before contact; -1 if it was refused or there was no contact.
  double manipulator_iou = -1;
  /// "" for a mask; else "no contact", "out of view", "refused: ...", or "arm in mask".
  std::string failure;
  double segment_ms = 0;  ///< contact to mask, wall time
  double grabcut_ms = 0;  ///< GrabCut's time on its frame, the same run: the speed baseline
  segmentation::RegionFeatures features;  ///< of the active mask
  cv::Mat strip;  ///< figure 3-11: the contact frame, the motion evidence, the mask (RGB)
  cv::Mat contact_rgb, mask;  ///< the found contact's frame and the active mask (empty if refused)
};

/// Runs first contact and active segmentation over `poke`'s frames as the service would,
/// and GrabCut on the frame before contact as the baseline; scores both against the truth.
PokeScore ScorePoke(const RecordedPoke& poke, const ScoringOptions& options);

}  // namespace gazed::poke_eval
