#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "service/behaviour/arbiter.h"
#include "service/behaviour/poke_plan.h"
#include "service/behaviour/poke_record.h"
#include "service/behaviour/poke_store.h"
#include "service/robot/robot.h"
#include "service/stages/gaze_stage.h"
#include "service/stages/segmentation_stage.h"
#include "tracking/arm_geometry.h"
#include "tracking/head_geometry.h"
#include "tracking/stereo_point.h"

namespace gazed {

/// A poke that cannot start now: another is in flight, or the service is stopping.
class PokeBusy : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Poking (thesis 3.3, 7.3) as the arbiter's second client: takes the head and the arms,
/// fixates the target and holds the head still, finds how far it is by stereo, sweeps the
/// flipper through it while SegmentationStage watches for the contact and cuts the object
/// out, then retracts and stores the record. Or it strikes nothing and watches the
/// fixated target until someone else pokes it (6.4). A contact before the robot's sweep
/// began is someone else's too. One poke at a time, each on the behaviour's own thread;
/// callers follow it by id (a long-running operation). Thread-safe.
class PokeBehaviour {
 public:
  struct Options {
    tracking::Pinhole camera;  ///< the left eye's (both eyes are alike)
    tracking::HeadGeometry head;
    tracking::ArmGeometry arm;
    tracking::StereoPointOptions stereo;  ///< for the target's distance
    tracking::StereoNearOptions stereo_near;  ///< ... from the edges of a plain face
    double settle_s = 0.6;  ///< robot time the fixation settles before the head is held, > 0
    double still_s = 0.2;   ///< and the held head before its frames are used, > 0
    double timeout_s = 120;       ///< wall time a poke may take (a paused sim takes forever), > 0
    double attention_hold_s = 2;  ///< after a poke, attention waits this long, robot time, >= 0
    double watch_s = 30;          ///< kWatch waits this long for someone else's poke, robot time, > 0
    /// Idle poking (thesis 3.3): this long after the last poke (robot time), with nothing
    /// holding the head or the arms, poke what attention fixates if it seems within reach
    /// (where the eyes verge); else an egomap entry within reach, the one tried longest
    /// ago; the four actions in turn. An idle poke that ends before the arm moves (out of
    /// reach after all, no distance) is logged, not stored. 0: off.
    double idle_every_s = 0;
  };

  /// Called with each poke once it has finished and been stored, on the poke's thread, before
  /// it shows as finished: a client that sees it done finds what it taught.
  using Finished = std::function<void(const PokeRecord&)>;
  /// Called with each poke as it enters a phase (fixating, reaching, watching, contact,
  /// segmenting), on the thread that moved it on, outside the poke's lock. An idle poke shows
  /// from reaching on: one whose arm never moves is not a poke (it is not stored either).
  using Staged = std::function<void(const PokeRecord&)>;
  /// Everything must outlive it.
  PokeBehaviour(Robot& robot, GazeStage& gaze, SegmentationStage& segmentation, Arbiter& arbiter, PokeStore& store,
                const Options& options, Finished on_finished = {}, Staged on_stage = {});
  /// Stop(), then joins the poke's thread.
  ~PokeBehaviour();

  /// Cancels the poke in flight (the arm retracts) and refuses new ones.
  void Stop();

  /// Starts a poke at `target` with `action`; returns it as it starts (kFixating). An idle
  /// poke in flight is cancelled first (waiting up to 10 s for its arm to retract).
  /// `watch_s`: how long kWatch waits (0: Options::watch_s).
  /// @throws GazeRequestError for a target that is malformed or out of the head's reach,
  /// PokeBusy while another is in flight (naming it), PokeStoreError if the store fails.
  PokeRecord Start(const LookTarget& target, PokeAction action, double watch_s = 0) {
    return Start(target, action, watch_s, false);
  }
  /// Poke `number`, in flight or finished; nullopt if there is none.
  std::optional<PokeRecord> Get(uint64_t number, bool with_images = true) const;
  /// Finished pokes, newest first, numbered below `before` (0: any), without images.
  std::vector<PokeRecord> List(uint64_t before, int limit) const;
  /// Cancels `number` if in flight and waits (up to 10 s) for it to end; returns it as it
  /// is then; nullopt if there is no such poke.
  std::optional<PokeRecord> Cancel(uint64_t number);
  /// Poke `number` once it has changed since `*version` (0 at first) or is final, waiting
  /// until `deadline`; updates `*version`. nullopt if there is no such poke.
  std::optional<PokeRecord> WaitChange(uint64_t number, uint64_t* version,
                                       std::chrono::steady_clock::time_point deadline) const;

 private:
  struct Running;
  PokeRecord Start(const LookTarget& target, PokeAction action, double watch_s, bool idle);
  /// What an idle poke strikes: where to look, its name for the log, and how.
  struct IdleTarget {
    LookTarget look;
    std::string name;
    PokeAction action;
  };
  /// Starts an idle poke, if one is due, nothing else runs and something seems within reach.
  void StartIdlePoke();
  std::optional<IdleTarget> ChooseIdleTarget(double now_s) const;
  /// The first of the four strikes, in turn, that can reach `p_Torso` from the arms' pose now; none if out of reach.
  std::optional<PokeAction> IdleActionFor(const Eigen::Vector3d& p_Torso) const;
  void Loop(const std::stop_token& stop);
  void Run(Running& run);
  // Run's phases, in order. Each returns false once the poke has to end, with the outcome
  // in `run`.
  bool Fixate(Running& run);
  void Locate(Running& run);
  bool Strike(Running& run);
  bool WatchForPoke(Running& run);
  bool Collect(Running& run);
  /// Ends `run` as its outcome says: retracts the arm if it is out, gives back the head
  /// and the arms, stores the record.
  void End(Running& run);
  /// Records `stage` and `message` as how `run` ends; returns false for the phases.
  static bool Outcome(Running& run, PokeStage stage, const std::string& message);
  /// The outcome of a WaitUntil that gave up: cancelled, or failed.
  static bool Stopped(Running& run);
  /// Where the target is in the held view: the tracker's target, or the centre.
  Eigen::Vector2d FixatedPixel(const Running& run) const;
  /// A watch on `box` (left image px) that reports into `run`.
  SegmentationStage::Watch WatchFor(Running& run, const cv::Rect& box);
  /// Waits until `ready`, polling; false if the poke was cancelled or timed out meanwhile.
  bool WaitUntil(Running& run, const std::function<bool()>& ready);
  bool WaitRobotSeconds(Running& run, double seconds);
  void Update(PokeStage stage, const std::string& message);
  /// Moves the arm along `path` on the control tick; Running::path_done tells when it is over.
  void Follow(Running& run, ArmPath path);
  void Finish(Running& run, PokeStage stage, const std::string& message);

  Robot& robot_;
  GazeStage& gaze_;
  SegmentationStage& segmentation_;
  Arbiter& arbiter_;
  PokeStore& store_;
  Options options_;
  Finished on_finished_;
  Staged on_stage_;

  mutable std::mutex mutex_;
  mutable std::condition_variable changed_;
  std::optional<PokeRecord> current_;  // in flight, or the last to finish
  uint64_t version_ = 0;               // bumped at every change of current_
  std::shared_ptr<Running> running_;   // the one in flight
  bool stopping_ = false;
  double idle_after_s_ = 0;  // robot time the next idle poke may start
  uint64_t idle_pokes_ = 0;  // the action idle poking tries first next, of the four in turn
  std::map<std::string, double> idle_tried_s_;  // robot time idle poking last started at each target
  std::jthread thread_;  // last
};

}  // namespace gazed
