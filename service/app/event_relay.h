#pragma once

#include <atomic>
#include <mutex>
#include <map>
#include <thread>

#include "service/base/event_log.h"
#include "service/stages/gaze_events.h"
#include "service/stages/head_pose_stage.h"
#include "service/stages/recognition_stage.h"

namespace gazed {

/// Hands what the stages report to the one result stream: every gaze event and flat-track
/// pose, read on the relay's own thread (the stages are not slowed), and recognition's
/// results as objects come into view and leave it. Thread-safe.
class EventRelay {
 public:
  /// `gaze` and `head_pose` may be null; those given, and `log`, must outlive the relay.
  EventRelay(EventLog& log, const GazeEvents* gaze, const HeadPoseStage* head_pose);
  ~EventRelay();
  /// Stops reading the stages (before they go); OnRecognition still posts. Idempotent.
  void Stop();
  EventRelay(const EventRelay&) = delete;
  EventRelay& operator=(const EventRelay&) = delete;

  /// A frame's recognition (RecognitionStage::set_on_result): recognition.seen for an
  /// object come into view, recognition.gone for one not seen on 10 frames running.
  void OnRecognition(const RecognitionResult& result);

 private:
  void Relay();

  EventLog& log_;
  const GazeEvents* gaze_;
  const HeadPoseStage* head_pose_;
  std::mutex seen_mutex_;
  std::map<int, int> missed_;  // objects in view: frames since each was last seen
  std::atomic<bool> stop_{false};
  std::thread thread_;  // last: started once the rest is made
};

}  // namespace gazed
