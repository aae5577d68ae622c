#pragma once

#include <optional>
#include <string>

#include <opencv2/core.hpp>

namespace gazed::tracking {

/// Who asked for a target: every influence on gaze goes through the tracker (figure 8-1).
enum class TargetSource { kAttention, kEgomap, kRequest, kRecognition };

enum class TrackerState {
  kIdle,      ///< no target
  kTracking,  ///< following the target
  kSlipping,  ///< correlation dropped below the slip threshold: one more miss and it is lost
  kLost,      ///< gave up; waiting for a new target (Reacquire)
};

const char* TrackerStateName(TrackerState state);

/// Whether the tracker follows a target now: tracking it, or slipping but not yet lost.
inline bool FollowsTarget(TrackerState state) {
  return state == TrackerState::kTracking || state == TrackerState::kSlipping;
}

/// Why the tracker gave up on its target (thesis 8.5: the tracker must notice it has lost
/// it, or every influence on gaze follows a phantom).
enum class TrackLoss {
  kNone,
  kSlipped,      ///< the correlation stayed below the slip threshold
  kOutOfView,    ///< the eye's own motion carried the target out of the image
  kFeatureless,  ///< the patch has no contrast: a correlation there means nothing
};

const char* TrackLossName(TrackLoss loss);

/// What the tracker knows after a frame.
struct TrackResult {
  TrackerState state = TrackerState::kIdle;
  cv::Point2d pixel;          ///< target centre in this frame (valid unless idle or lost)
  double correlation = 0;     ///< normalised correlation of the best match, [-1, 1]
  TargetSource source = TargetSource::kAttention;
  bool reacquired = false;    ///< took a new target from the attention map this frame
  TrackLoss loss = TrackLoss::kNone;  ///< why it was lost, on the frame it was
};

/// Options of Tracker.
struct TrackerOptions {
  int template_px = 21;          ///< side of the square template, px: odd, >= 3
  int search_radius_px = 32;     ///< the largest per-frame displacement searched, px, > 0
  double slip_correlation = 0.7; ///< below this the target is slipping, [-1, 1]
  int frames_to_lose = 3;        ///< consecutive slipping frames before it is lost, > 0
  /// Blend of a good match into the template (drift vs change), [0, 1].
  double template_update = 0.05;
  /// Standard deviation of the template's grey levels (0-255) below which a patch is
  /// featureless: normalised correlation of flat patches is ~1 anywhere. >= 0.
  double min_contrast = 4.0;
  /// A recognised object refixated (TargetSource::kEgomap) on a featureless patch, such as
  /// the middle of a plain face, is committed to the nearest patch this near that has
  /// contrast and still holds the colour at the pixel: the object's own edge. [0, 200]; 0: never.
  int commit_near_px = 40;

  /// True if every field is in range; else false naming each offending field, its value
  /// and its range in `error` (if not null).
  bool IsValid(std::string* error) const;
};

/// The 30 Hz tracker (thesis 8.5): commits to a target and follows it from frame to frame
/// by normalised correlation of a template within a search window placed where the eye's
/// own motion predicts the target; detects slipping when the correlation drops, and
/// reacquires from the attention locus once lost. Not thread-safe.
class Tracker {
 public:
  using Options = TrackerOptions;

  /// @throws std::invalid_argument if !options.IsValid().
  explicit Tracker(const Options& options = {});

  /// The one entry point for gaze targets: commit to what is at `pixel` in `rgb` now
  /// (pixel() says where: a refixated object's plain patch moves to its edge, see
  /// commit_near_px). Clamped into the image so the template fits. Returns false, and the
  /// state is lost (kFeatureless), if the patch there has nothing to track.
  bool Commit(const cv::Mat& rgb, const cv::Point2d& pixel, TargetSource source);
  /// Drops the target (state idle).
  void Release() { state_ = TrackerState::kIdle; }

  /// Finds the target in a new frame; `predicted_shift_px` is the image shift the eye's
  /// own motion caused since the last frame. A target predicted outside the image is lost
  /// at once (kOutOfView). If the target is lost and `attention_locus` is given, commits
  /// to it (reacquired, if it has contrast).
  TrackResult Update(const cv::Mat& rgb, const cv::Point2d& predicted_shift_px,
                     const cv::Point2d* attention_locus = nullptr);

  TrackerState state() const { return state_; }
  /// Why the target was last lost (kNone while tracking).
  TrackLoss loss() const { return loss_; }
  cv::Point2d pixel() const { return pixel_; }
  TargetSource source() const { return source_; }
  /// The target is now attention's, whoever asked for it: attention may lead the gaze on.
  void HandToAttention() { source_ = TargetSource::kAttention; }

 private:
  /// The patch at `pixel` has contrast.
  bool Textured(const cv::Mat& rgb, const cv::Point2d& pixel) const;
  /// The nearest point within commit_near_px whose patch has contrast and holds the colour
  /// at `pixel`; none if there is none.
  std::optional<cv::Point2d> NearestTextured(const cv::Mat& rgb, const cv::Point2d& pixel) const;
  /// Best normalised-correlation match of `templ` (CV_8UC3) in `rgb` within `window`
  /// (clipped to the image); returns the centre and writes the correlation.
  static cv::Point2d Match(const cv::Mat& rgb, const cv::Mat& templ, cv::Rect window, double* correlation);
  /// Looks for the target around `predicted`; updates state, pixel and template.
  void Follow(const cv::Mat& rgb, const cv::Point2d& predicted, double* correlation);

  Options options_;
  TrackerState state_ = TrackerState::kIdle;
  TargetSource source_ = TargetSource::kAttention;
  cv::Mat template_;
  cv::Point2d pixel_;
  int slipping_frames_ = 0;
  TrackLoss loss_ = TrackLoss::kNone;
};

}  // namespace gazed::tracking
