#pragma once

#include <deque>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "segmentation/apparent_motion.h"
#include "segmentation/contact_detector.h"
#include "segmentation/poke_segmentation.h"

namespace gazed::segmentation {

struct PokeWatchOptions {
  ContactOptions contact;
  PokeSegmentationOptions segmentation;
  /// New motion must reach this box on the image centre (the fixation) to be a contact,
  /// px, [4, 256]: the arm coming into view beside the target is not the target moving.
  int watch_px = 32;
  /// Where to watch instead, image pixels (e.g. where the flipper's sweep will pass);
  /// empty: the watch_px square on the image centre.
  cv::Rect watch_box;
  /// Contacts one watch may cut, [1, 8]. A contact whose cut is refused does not end the
  /// watch while more are allowed: a contact called early, on the arm's own motion before it
  /// meets the object, leaves nothing to cut, and the real one comes frames later.
  int max_contacts = 3;

  /// True if every field is in range; else false naming each offending field.
  bool IsValid(std::string* error) const;
};

/// What a watched poke made of the scene, once the frame after contact has been seen.
struct PokeWatchResult {
  int contact_frame = 0;  ///< frames added before the contact frame
  Contact contact;
  PokeSegmentation object;          ///< active segmentation (SegmentPoke)
  cv::Mat before_rgb, contact_rgb;  ///< the frame before contact and the contact frame
  /// The last frames before contact, oldest first, up to three: for SegmentManipulator,
  /// whose arm or hand it was, which can wait until the object's mask is out.
  std::vector<cv::Mat> frames_before;
};

/// Watches a poke frame by frame as it happens, from a still camera fixating the target:
/// apparent motion, first contact near the fixation (3.4), then on the frame after contact
/// the object's figure/ground (3.5, 3.6) and the frames the manipulator's needs (6.4). Knows
/// nothing of who pokes, so a person's hand striking the target is found as the robot's
/// flipper is. Not thread-safe.
class PokeWatcher {
 public:
  /// @throws std::invalid_argument if !options.IsValid().
  explicit PokeWatcher(const PokeWatchOptions& options = {});

  /// Feeds the next frame (CV_8UC3 RGB, all of one size). Returns a result on the frame
  /// after each contact, and nullopt on other frames. The watch is done after a result with
  /// a mask, or after max_contacts results (later frames are ignored); after a refused one
  /// it goes on looking for the next contact.
  /// @throws std::invalid_argument for an empty frame or one of another size or type.
  std::optional<PokeWatchResult> Add(const cv::Mat& rgb);

  int frames() const { return frames_; }
  /// The frame of the contact being cut, between finding it and returning its result.
  std::optional<int> contact_frame() const { return contact_frame_; }
  int contacts() const { return contacts_; }
  bool done() const { return done_; }

 private:
  PokeWatchOptions options_;
  ApparentMotion model_;
  ContactDetector detector_;
  std::deque<cv::Mat> motion_, rgb_;  // the last few frames' motion and frames
  std::optional<Contact> contact_;
  std::optional<int> contact_frame_;
  int frames_ = 0, contacts_ = 0;
  bool done_ = false;
};

}  // namespace gazed::segmentation
