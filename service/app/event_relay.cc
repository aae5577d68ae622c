#include "service/app/event_relay.h"

#include <chrono>

namespace gazed {
namespace {

constexpr auto kWait = std::chrono::milliseconds(50);  // each source in turn, so stopping is prompt
constexpr int kGoneAfterFrames = 10;  // recognition misses an object on a frame now and then

}  // namespace

EventRelay::EventRelay(EventLog& log, const GazeEvents* gaze, const HeadPoseStage* head_pose)
    : log_(log), gaze_(gaze), head_pose_(head_pose), thread_([this] { Relay(); }) {}

EventRelay::~EventRelay() { Stop(); }

void EventRelay::Stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

void EventRelay::Relay() {
  uint64_t gaze_after = gaze_ ? gaze_->count() : 0, pose_after = 0;
  if (head_pose_ != nullptr) {
    const std::optional<HeadPoseSample> latest = head_pose_->Latest();
    pose_after = latest ? latest->count : 0;
  }
  while (!stop_) {
    // Waits on one source at a time and takes what the other has without waiting: poses
    // come at frame rate and must not starve the gaze's events.
    const auto now = std::chrono::steady_clock::now();
    if (gaze_ == nullptr && head_pose_ == nullptr) std::this_thread::sleep_for(kWait);
    if (gaze_ != nullptr) {
      for (auto e = gaze_->WaitAfter(gaze_after, now + kWait); e; e = gaze_->WaitAfter(gaze_after, now)) {
        gaze_after = e->count;
        // The detail of most gaze events is the target's id: what the event is about.
        const bool about_target = e->detail.find(' ') == std::string::npos;
        log_.Post({0, 0, e->time_s, "gaze." + e->kind, about_target ? e->detail : "", e->detail, {}});
      }
    }
    if (head_pose_ == nullptr) continue;
    for (auto p = head_pose_->WaitNewer(pose_after, gaze_ ? now : now + kWait); p; p = head_pose_->WaitNewer(pose_after, now)) {
      pose_after = p->count;
      const headpose::HeadPoseEstimate& e = p->estimate;
      log_.Post({0, 0, 0, "headpose.pose", e.tracked ? "person" : "",
                 e.tracked ? (e.oriented ? "tracked, oriented" : "tracked") : "no head in view",
                 {{"tracked", e.tracked}, {"oriented", e.oriented}, {"yaw_deg", e.euler.yaw}, {"pitch_deg", e.euler.pitch},
                  {"roll_deg", e.euler.roll}, {"confidence", e.confidence}, {"frame_sequence", static_cast<double>(p->frame_sequence)}}});
    }
  }
}

void EventRelay::OnRecognition(const RecognitionResult& result) {
  const std::lock_guard lock(seen_mutex_);
  for (auto& [object, missed] : missed_) ++missed;
  for (const ObjectSighting& s : result.sightings) {
    if (missed_.count(s.object) == 0) {
      log_.Post({0, 0, 0, "recognition.seen", ObjectId(s.object), "in view",
                 {{"centre_u", s.centre.x}, {"centre_v", s.centre.y}, {"confidence", s.confidence}, {"scale", s.scale},
                  {"frame_sequence", static_cast<double>(result.sequence)}}});
    }
    missed_[s.object] = 0;
  }
  for (auto it = missed_.begin(); it != missed_.end();) {
    if (it->second < kGoneAfterFrames) {
      ++it;
      continue;
    }
    log_.Post({0, 0, 0, "recognition.gone", ObjectId(it->first), "out of view", {}});
    it = missed_.erase(it);
  }
}

}  // namespace gazed
