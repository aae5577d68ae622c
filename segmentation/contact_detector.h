#pragma once

#include <optional>
#include <string>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

namespace gazed::segmentation {

struct ContactOptions {
  double significance = 5.0;  ///< apparent motion above this is motion, > 0
  int bin_px = 8;             ///< side of the low-resolution bins (figure 3-4), [2, 64]
  double bin_fraction = 0.08; ///< a bin moves when this share of its pixels do, (0, 1]
  /// How far, in bins, the arm may move from one frame to the next, [0, 16]. Its motion is
  /// carried on at its velocity (the best translation within this reach between the last
  /// two frames' moving bins) and reaches only there, so an object giving way right beside
  /// it is seen.
  int arm_reach_bins = 2;
  /// How far, in bins, beyond that reach new motion may appear and still be the arm's doing:
  /// about an object's size (a struck object's far edge moves too), > arm_reach_bins, <= 64.
  int spread_bins = 8;
  /// New moving bins, beyond the arm's reach and within the spread, that make an impact, >= 1.
  int min_new_bins = 5;

  /// True if every field is in range; else false naming each offending field.
  bool IsValid(std::string* error) const;
};

/// An impact: where the motion spread further than the arm could have moved.
struct Contact {
  cv::Rect region;     ///< image pixels: the bins of the new motion
  cv::Point2f centre;  ///< image pixels: their centre
  int new_bins = 0;
};

/// First contact (thesis 3.4, figure 3-4): motion is binned at low resolution and followed
/// from frame to frame. The arm's motion spreads only as far as the arm moves; an impact is
/// a sudden spread of motion next to the motion before it over a much wider distance. (Not
/// only through moving bins: a plain object pushed along changes only at its leading and
/// trailing edges, which the arm's motion does not join.)
/// Knows nothing of who pokes, so a person's hand poking an object is found as the robot's
/// flipper is (chapter 6). The camera must be still. Not thread-safe.
class ContactDetector {
 public:
  explicit ContactDetector(const ContactOptions& options = {});

  /// Feeds one frame's apparent motion (CV_32FC1, ApparentMotion::Update). Returns the
  /// contact if this frame holds one with new motion in `near` (image pixels; empty:
  /// anywhere): a box on the fixated target, so the arm coming into view beside it is not
  /// taken for the target starting to move.
  /// @throws std::invalid_argument for an empty or non-CV_32FC1 map.
  std::optional<Contact> Update(const cv::Mat& significance, const cv::Rect& near = {});
  /// The moving bins of the last frame (CV_8UC1, 255 moving), for figures.
  const cv::Mat& moving_bins() const { return moving_; }
  void Reset() {
    moving_.release();
    earlier_.release();
  }

 private:
  cv::Mat ArmReach() const;

  ContactOptions options_;
  cv::Mat moving_, earlier_;  // the last frame's moving bins and the frame's before
};

}  // namespace gazed::segmentation
