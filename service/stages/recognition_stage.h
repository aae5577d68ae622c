#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "gaze_msgs/msg/RecognitionPubSubTypes.h"
#include "recognition/known_objects.h"
#include "service/base/frame.h"
#include "service/base/latest_worker.h"
#include "service/dds/dds_endpoint.h"
#include "service/dds/dds_participant.h"

namespace gazed {

/// A known object seen on a frame.
struct ObjectSighting {
  int object = 0;
  cv::Rect box;          ///< the implicated regions' bounding box, px
  cv::Point2f centre;    ///< where its centre is, px
  double scale = 1;      ///< its size against its views'
  double confidence = 0; ///< [0.5, 1): s / (s + 8), s the confirmed score per view of the object; weaker are not sightings
};

/// What recognition made of one frame.
struct RecognitionResult {
  int64_t stamp_ns = 0;
  uint64_t sequence = 0;
  int known_objects = 0;
  std::vector<ObjectSighting> sightings;  ///< best first
  double recognise_ms = 0;                ///< wall time of the search
};

/// "objects/<n>", the id the service gives object n; and back (nullopt for anything else).
std::string ObjectId(int object);
std::optional<int> ParseObjectId(const std::string& id);

/// Recognition (thesis 5.3) on the left eye's frames, on the stage's own worker: while any
/// object is known, each frame is searched for them all and what is found is published on
/// rt/gazed/recognition; a frame the worker has no time for gives way to the next, so the
/// sim never waits for it. What is known is replaced whole (SetKnown) when a poke teaches
/// something new. Thread-safe.
class RecognitionStage {
 public:
  /// `frame_id`: the left eye's optical frame. @throws std::runtime_error if the writer
  /// cannot be made.
  RecognitionStage(DdsParticipant& dds, std::string frame_id);

  /// Frame-loop sink of the left eye; returns at once.
  void OnFrame(const Frame& frame);
  /// Told of each frame's result on the worker, after it is published; it must only
  /// hand it on. Set before the first frame.
  void set_on_result(std::function<void(const RecognitionResult&)> on_result) { on_result_ = std::move(on_result); }
  /// What is recognised from the next frame on; null or empty: nothing, and no work.
  void SetKnown(std::shared_ptr<const recognition::KnownObjects> known);
  std::shared_ptr<const recognition::KnownObjects> known() const;

  /// Searches `frame` now, on the caller's thread.
  RecognitionResult Recognise(const Frame& frame) const;
  /// The object whose segmentation in `rgb` comes nearest `px`, within `within_px`
  /// (KnownObjects::At), searched now on the caller's thread: "objects/<n>", or "" if no
  /// known one is there.
  std::string ObjectAt(const cv::Mat& rgb, cv::Point px, int within_px = 4) const;
  /// Where object `id` ("objects/<n>") is seen in `rgb`, searched now on the caller's
  /// thread: its best sighting; none if it is not seen or not known.
  std::optional<ObjectSighting> Locate(const cv::Mat& rgb, const std::string& id) const;

 private:
  void Work(const Frame& frame);

  std::string frame_id_;
  TypedWriter<gaze_msgs::msg::RecognitionPubSubType> writer_;
  mutable std::mutex mutex_;
  std::shared_ptr<const recognition::KnownObjects> known_;
  std::function<void(const RecognitionResult&)> on_result_;
  std::unique_ptr<LatestWorker<Frame>> worker_;  // last: stopped first
};

}  // namespace gazed
