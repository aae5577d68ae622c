#pragma once

#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "segmentation/poke_segmentation.h"

namespace gazed::segmentation {

/// The manipulator that made a contact, from the frames before it.
struct ManipulatorSegmentation {
  cv::Mat mask;           ///< CV_8UC1, 255 on the manipulator; empty if refused
  cv::Point velocity_px;  ///< its apparent motion per frame just before contact
  std::string refused;    ///< why there is no mask; empty if there is
};

/// Manipulator segmentation (thesis 6.4): the manipulator moves towards the object at a
/// roughly constant velocity just before contact, so the region moving at that velocity
/// seeds the figure, still texture the ground, and the same minimum cut as for objects
/// finds it. Motion here is the difference between successive frames, not ApparentMotion:
/// a manipulator sweeping in has been moving for longer than that model's memory. Its
/// velocity is the best translation between successive differences. Whose arm it is does
/// not matter: the robot's, or a person's hand.
/// `frames`: the last frames before contact (CV_8UC3 RGB, one size), oldest first, at
/// least 3; the figure is of the last. A difference counts as motion beyond `options`'
/// significance times min_sigma (camera noise); weights and size limits are `options`'
/// (max_area_fraction is ignored: an arm may fill much of the view).
/// @throws std::invalid_argument for fewer than three frames, mismatched frames or invalid options.
ManipulatorSegmentation SegmentManipulator(const std::vector<cv::Mat>& frames, const PokeSegmentationOptions& options = {},
                                           double min_sigma = 3.0);

}  // namespace gazed::segmentation
