#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>

#include "segmentation/manipulator_segmentation.h"
#include "segmentation/poke_watcher.h"
#include "service/base/frame.h"
#include "service/base/latest_worker.h"

namespace gazed {

/// What the stage made of one watched poke.
struct WatchedPoke {
  segmentation::PokeWatchResult result;
  segmentation::ManipulatorSegmentation manipulator;  ///< whose arm or hand struck
  double contact_s = 0;   ///< the contact frame's stamp, s of the robot clock
  double segment_ms = 0;  ///< wall time from the frame after contact to the object's mask
  /// The watch's last result: a mask, or the last refusal it may make. A refused cut that
  /// is not final may be followed by a later contact's.
  bool final = true;
};

/// Active segmentation on the left eye's frames (thesis ch. 3, 6), on the stage's own
/// worker: while a watch is on, every frame goes through a segmentation::PokeWatcher;
/// otherwise frames are let go at once. The watch reports each contact and then its
/// segmentation through its callbacks, on the worker, until one gives a mask or the
/// watcher's contacts are used up (PokeWatchOptions::max_contacts). Thread-safe.
class SegmentationStage {
 public:
  struct Watch {
    std::function<void(double contact_s)> on_contact;
    std::function<void(const WatchedPoke&)> on_result;
    cv::Rect watch_box;  ///< where contact may happen, left image px; empty: the centre
  };
  /// `in_step`: while watching, OnFrame() waits for the frame before to be worked, so a
  /// sim in fast or paused mode loses none. @throws std::invalid_argument for bad options.
  SegmentationStage(const segmentation::PokeWatchOptions& options, bool in_step);

  /// Frame-loop sink of the left eye. Returns at once unless watching in step.
  void OnFrame(const Frame& frame);
  /// Watches from the next frame on, replacing any watch, whose callbacks are not called
  /// once this returns. Callbacks must not call back into the stage.
  void StartWatch(Watch watch);
  /// Ends the watch; its callbacks are not called once this returns.
  void StopWatch();
  bool watching() const;

 private:
  struct Watching {
    uint64_t generation = 0;
    segmentation::PokeWatcher watcher;
    Watch callbacks;
    double contact_s = 0;
  };
  void Work(const Frame& frame);

  segmentation::PokeWatchOptions options_;
  mutable std::mutex mutex_;
  uint64_t generation_ = 0;  // bumped by each StartWatch and StopWatch
  std::optional<Watch> next_;  // a watch to start at the next frame
  std::unique_ptr<Watching> watching_;  // worker only
  std::unique_ptr<LatestWorker<Frame>> worker_;  // last: stopped first
};

}  // namespace gazed
