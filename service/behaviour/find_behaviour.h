#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <variant>

#include <Eigen/Core>

#include "service/behaviour/lexicon.h"
#include "service/behaviour/look_behaviour.h"
#include "service/stages/recognition_stage.h"

namespace gazed {

/// A find that ended without its object; `code` says why.
class FindError : public std::runtime_error {
 public:
  enum class Code { kNeverNamed, kGone, kNeverSeen, kNotReady, kDeadline, kSuperseded, kCancelled, kShuttingDown };
  FindError(Code code, const std::string& message) : std::runtime_error(message), code_(code) {}
  Code code() const { return code_; }

 private:
  Code code_;
};

/// How a find came upon its object.
enum class FoundBy {
  kLastPlace,      ///< where the egomap last saw it (or, never seen since, where it was poked)
  kSearchedNearby, ///< by looking around that place
};
const char* FoundByName(FoundBy by);

/// A find that fixated its object.
struct Found {
  std::string word, target;  ///< the word asked for, and what it names ("objects/<n>", "person")
  FoundBy by = FoundBy::kLastPlace;
  GazeSnapshot gaze;         ///< as it ended: the tracker on the object
  tracking::GazeDirection direction;  ///< of the fixation, from the egomap origin, torso frame
  double distance_m = 0;     ///< from the egomap origin
  cv::Point2d pixel;         ///< the object's centre in the left image
  double confidence = 0;     ///< recognition's ([0.5, 1)); 1 for the person's face
  int looks = 0;             ///< gaze shifts it took
  double robot_s = 0, wall_ms = 0;  ///< what it took
};

/// Find by name (thesis 10.2): a word invokes its object; the egomap drives the eyes to
/// its last known place, recognition looks for it there and, if it is not there, around
/// it, and it is fixated. A person's word looks for the face. Finds run one at a time on
/// the behaviour's own thread (each look takes the head from the arbiter): a find for the
/// same thing joins the one on its way (it ends when every client that asked has gone), a
/// find for another supersedes it. A poke in flight is not interrupted: each look waits
/// for the arm to be back at rest. Thread-safe.
class FindBehaviour {
 public:
  /// Recognition's best sighting of an object in an image (RecognitionStage::Locate).
  using Sight = std::function<std::optional<ObjectSighting>(const cv::Mat& left_rgb, const std::string& id)>;
  /// Where an object was last poked (torso frame, m), if it ever was.
  using PokedAt = std::function<std::optional<Eigen::Vector3d>(const std::string& id)>;

  using Result = std::variant<Found, FindError>;
  /// Told how each find ended, with its word, on the behaviour's thread.
  using OnEnd = std::function<void(const std::string& word, const Result& result)>;

  /// All must outlive it.
  FindBehaviour(const Lexicon& lexicon, LookBehaviour& look, const Arbiter& arbiter, GazeStage& gaze, Sight sight,
                PokedAt poked_at, OnEnd on_end = {});
  ~FindBehaviour();

  /// Ends the finds on their way (kShuttingDown) and refuses new ones.
  void Stop();

  using Done = std::function<void(const Result&)>;
  /// Starts finding what `word` names; `done` runs once, on another thread. `cancelled`
  /// is asked now and then (the client went away). @throws NamingError(kInvalid) for a
  /// malformed word and FindError(kNeverNamed, kShuttingDown); then `done` never runs.
  void Find(const std::string& word, std::chrono::steady_clock::time_point deadline, std::function<bool()> cancelled,
            Done done);

 private:
  struct Job;
  void Work();
  Result Run(Job& job);
  Result FindObject(Job& job, const std::string& target);
  /// Looks at `target` and waits for the look to end; the look's error if it failed
  /// (out of reach, no frame yet). @throws FindError if the find ends meanwhile.
  LookBehaviour::Result LookAndWait(Job& job, const LookTarget& target);
  /// Recognition's sighting of `target` on up to three frames newer than the gaze's last
  /// motion, near the tracked pixel if `near_target`; none if it is not seen.
  std::optional<ObjectSighting> Confirm(Job& job, const std::string& target, bool near_target);
  /// Throws the FindError that stops `job` now, if any.
  void CheckGoing(Job& job) const;
  void FileSighting(const Job& job, const std::string& target, const GazeView& view, const ObjectSighting& seen);
  Found FoundAt(const Job& job, const std::string& target, FoundBy by, const ObjectSighting& seen) const;

  const Lexicon& lexicon_;
  LookBehaviour& look_;
  const Arbiter& arbiter_;
  GazeStage& gaze_;
  Sight sight_;
  PokedAt poked_at_;
  OnEnd on_end_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::shared_ptr<Job>> queue_;
  std::shared_ptr<Job> running_;
  std::atomic<bool> stopping_{false};
  std::thread worker_;  // last: started once the rest is made
};

}  // namespace gazed
