#include "service/stages/segmentation_stage.h"

#include <stdexcept>

namespace gazed {

SegmentationStage::SegmentationStage(const segmentation::PokeWatchOptions& options, bool in_step) : options_(options) {
  if (std::string why; !options.IsValid(&why)) throw std::invalid_argument("segmentation options: " + why);
  worker_ = std::make_unique<LatestWorker<Frame>>([this](Frame& frame) { Work(frame); }, in_step);
}

void SegmentationStage::OnFrame(const Frame& frame) {
  if (!watching()) return;  // nothing to watch for: no work, and a sim in step is not held back
  worker_->Post(frame);
}

void SegmentationStage::StartWatch(Watch watch) {
  const std::lock_guard lock(mutex_);
  ++generation_;
  next_ = std::move(watch);
}

void SegmentationStage::StopWatch() {
  const std::lock_guard lock(mutex_);
  ++generation_;
  next_.reset();
}

bool SegmentationStage::watching() const {
  const std::lock_guard lock(mutex_);
  return next_.has_value() || (watching_ != nullptr && watching_->generation == generation_);
}

void SegmentationStage::Work(const Frame& frame) {
  {
    const std::lock_guard lock(mutex_);
    if (next_) {
      segmentation::PokeWatchOptions options = options_;
      options.watch_box = next_->watch_box;
      watching_ = std::make_unique<Watching>(Watching{generation_, segmentation::PokeWatcher(options), std::move(*next_)});
      next_.reset();
    }
    if (watching_ != nullptr && watching_->generation != generation_) watching_.reset();  // stopped
  }
  if (watching_ == nullptr || watching_->watcher.done()) return;
  const std::optional<int> had_contact = watching_->watcher.contact_frame();
  const auto start = std::chrono::steady_clock::now();
  std::optional<segmentation::PokeWatchResult> result = watching_->watcher.Add(frame.rgb);
  const double segment_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  const double stamp_s = static_cast<double>(frame.stamp_ns) * 1e-9;
  segmentation::ManipulatorSegmentation manipulator;  // after the timing: the object's mask comes first
  if (result && result->frames_before.size() >= 3) {
    manipulator = segmentation::SegmentManipulator(result->frames_before, options_.segmentation);
  } else if (result) {
    manipulator.refused = "contact came too soon: fewer than three frames before it";
  }
  // Callbacks run under the lock, for a watch not stopped meanwhile: once StopWatch() has
  // returned, the old watch's owner hears nothing more.
  const std::lock_guard lock(mutex_);
  if (watching_->generation != generation_) return;
  if (const std::optional<int> contact = watching_->watcher.contact_frame(); contact && contact != had_contact) {
    watching_->contact_s = stamp_s;
    if (watching_->callbacks.on_contact) watching_->callbacks.on_contact(stamp_s);
  }
  if (result && watching_->callbacks.on_result) {
    watching_->callbacks.on_result(
        WatchedPoke{std::move(*result), std::move(manipulator), watching_->contact_s, segment_ms, watching_->watcher.done()});
  }
}

}  // namespace gazed
