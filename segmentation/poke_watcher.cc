#include "segmentation/poke_watcher.h"

#include <stdexcept>

#include "common/option_checks.h"

namespace gazed::segmentation {
namespace {

// Kept: the motion of two frames before contact (the arm's), the contact frame and the
// next; the frames, one more before, for the manipulator's three before contact.
constexpr size_t kMotionKept = 4, kFramesKept = 5;

cv::Rect Centred(cv::Size image, int side) {
  return cv::Rect(image.width / 2 - side / 2, image.height / 2 - side / 2, side, side) & cv::Rect({}, image);
}

const PokeWatchOptions& Checked(const PokeWatchOptions& options) {
  if (std::string why; !options.IsValid(&why)) throw std::invalid_argument("PokeWatchOptions: " + why);
  return options;
}

}  // namespace

bool PokeWatchOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.Nested("contact", contact);
  check.Nested("segmentation", segmentation);
  check.InRange("watch_px", watch_px, 4, 256);
  check.InRange("max_contacts", max_contacts, 1, 8);
  return check.Done(error);
}

PokeWatcher::PokeWatcher(const PokeWatchOptions& options) : options_(Checked(options)), detector_(options.contact) {}

std::optional<PokeWatchResult> PokeWatcher::Add(const cv::Mat& rgb) {
  if (done_) return std::nullopt;
  if (rgb.empty() || rgb.type() != CV_8UC3 || (!rgb_.empty() && rgb.size() != rgb_.back().size())) {
    throw std::invalid_argument("PokeWatcher: frames must be CV_8UC3 RGB of one size");
  }
  motion_.push_back(model_.Update(rgb));
  rgb_.push_back(rgb.clone());
  if (motion_.size() > kMotionKept) motion_.pop_front();
  if (rgb_.size() > kFramesKept) rgb_.pop_front();
  const int frame = frames_++;
  const cv::Rect watch = options_.watch_box.empty() ? Centred(rgb.size(), options_.watch_px) : options_.watch_box;
  if (!contact_) {
    // Two frames of motion before contact are needed to follow the arm into it.
    if (frame < 2) return std::nullopt;
    contact_ = detector_.Update(motion_.back(), watch);
    if (contact_) contact_frame_ = frame;
    return std::nullopt;
  }
  // The frame after contact: motion_ holds two before, the contact frame and this one.
  PokeWatchResult result;
  result.contact_frame = *contact_frame_;
  result.contact = *contact_;
  const size_t c = rgb_.size() - 2;  // the contact frame
  result.object = SegmentPoke({{motion_[0], motion_[1]}, {motion_[2], motion_[3]}, rgb_[c - 1], rgb_[c]}, options_.segmentation);
  result.frames_before.assign(rgb_.begin() + static_cast<long>(c >= 3 ? c - 3 : 0), rgb_.begin() + static_cast<long>(c));
  result.before_rgb = rgb_[c - 1];
  result.contact_rgb = rgb_[c];
  contact_.reset();
  contact_frame_.reset();
  ++contacts_;
  done_ = result.object.refused.empty() || contacts_ >= options_.max_contacts;
  // Still watching: this frame's motion goes to the detector like any other's.
  if (!done_) {
    contact_ = detector_.Update(motion_.back(), watch);
    if (contact_) contact_frame_ = frame;
  }
  return result;
}

}  // namespace gazed::segmentation
