// The poke in flight, phase by phase: fixate, locate, strike (or watch), collect, retract.
#include <algorithm>
#include <cmath>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "service/base/log.h"
#include "service/behaviour/poke_behaviour.h"
#include "service/behaviour/poke_running.h"
#include "tracking/stereo_point.h"

namespace gazed {
namespace {

using Clock = std::chrono::steady_clock;
constexpr uint64_t kSettleTicks = 100;  // a look that needs no motion is done after this many ticks
constexpr int kWatchMarginPx = 16;      // about half an object: contact is watched for this far off the sweep
// A figure more on the arm than this is the arm. A struck object's lies partly under the
// arm's silhouette (the flipper is at it, the forearm passes over it): 17-33% in 8 pokes.
constexpr double kMaxOnArm = 0.5;
constexpr double kWatchLeadS = 0.5;     // 15 frames at 30 Hz: enough for the apparent-motion model
constexpr int kWatchedTargetPx = 32;    // a watched target's contact may come from any side: about an object

tracking::JointAngles HeadAnglesOf(const RobotState& state) {
  tracking::JointAngles q{};
  for (size_t j = 0; j < q.size(); ++j) q[j] = state.head[j].q_rad;
  return q;
}

const char* SideName(tracking::ArmSide side) { return side == tracking::ArmSide::kLeft ? "left" : "right"; }


// The robot's own arm as the left eye sees it, from its joint encoders and its model
// (self-knowledge): each link a thick line as wide as the arm.
cv::Mat ArmSilhouette(const tracking::Pinhole& camera, const Eigen::Isometry3d& X_TorsoLeft,
                      const tracking::ArmGeometry& geometry, tracking::ArmSide side, const tracking::ArmAngles& q) {
  constexpr double kArmWidthM = 0.06;
  cv::Mat silhouette = cv::Mat::zeros(camera.height, camera.width, CV_8UC1);
  const auto points = tracking::ArmPolyline(geometry, side, q);
  for (size_t i = 0; i + 1 < points.size(); ++i) {
    const auto a = tracking::PointToPixel(camera, X_TorsoLeft, points[i]);
    const auto b = tracking::PointToPixel(camera, X_TorsoLeft, points[i + 1]);
    if (!a || !b) continue;
    const double depth = (X_TorsoLeft.inverse() * points[i + 1]).z();
    const int width = std::max(2, static_cast<int>(camera.fx * kArmWidthM / std::max(depth, 0.1)));
    cv::line(silhouette, cv::Point(static_cast<int>(a->x()), static_cast<int>(a->y())),
             cv::Point(static_cast<int>(b->x()), static_cast<int>(b->y())), cv::Scalar(255), width);
  }
  return silhouette;
}

}  // namespace

tracking::ArmAngles ArmAnglesOf(const RobotState& state, tracking::ArmSide side) {
  tracking::ArmAngles q{};
  for (size_t j = 0; j < q.size(); ++j) q[j] = state.arms[static_cast<size_t>(side)][j].q_rad;
  return q;
}

bool PokeBehaviour::WaitUntil(Running& run, const std::function<bool()>& ready) {
  std::unique_lock lock(mutex_);
  while (true) {
    if (!run.cancelled.empty()) {
      run.failure = run.cancelled;
      return false;
    }
    if (Clock::now() > run.deadline) {
      run.failure = "timed out after " + std::to_string(static_cast<int>(options_.timeout_s)) +
                    " s (is the simulation paused? gazectl sim resume)";
      return false;
    }
    lock.unlock();
    const bool done = ready();
    lock.lock();
    if (done) return true;
    changed_.wait_for(lock, std::chrono::milliseconds(5));
  }
}

bool PokeBehaviour::WaitRobotSeconds(Running& run, double seconds) {
  const double until_s = robot_.State().time_s + seconds;
  return WaitUntil(run, [&] { return robot_.State().time_s >= until_s; });
}

void PokeBehaviour::Follow(Running& run, ArmPath path) {
  run.path_done = false;
  run.path_s = 0;
  auto shared = std::make_shared<const ArmPath>(std::move(path));
  robot_.SetArmControl([shared, start_s = std::optional<double>(), &run](const RobotState& state) mutable {
    if (!start_s) {
      start_s = state.time_s;
      run.path_started_s = state.time_s;
    }
    const double t = state.time_s - *start_s;
    run.path_s = t;
    if (t >= shared->duration_s()) run.path_done = true;
    Robot::ArmPositions q;
    for (auto& arm : q) arm.fill(std::nan(""));  // the other arm keeps its references
    const tracking::ArmAngles at = shared->At(t);
    std::copy(at.begin(), at.end(), q[static_cast<size_t>(shared->side)].begin());
    return std::optional<Robot::ArmPositions>(q);
  });
}

bool PokeBehaviour::Outcome(Running& run, PokeStage stage, const std::string& message) {
  run.end_stage = stage;
  run.end_message = message;
  return false;
}

bool PokeBehaviour::Stopped(Running& run) {
  const bool cancelled = run.failure == run.cancelled && !run.cancelled.empty();
  return Outcome(run, cancelled ? PokeStage::kCancelled : PokeStage::kFailed, run.failure);
}

void PokeBehaviour::Run(Running& run) {
  const auto preempted = [this, keep = run.shared_from_this()](const char* what) {
    return [this, keep, what] {
      const std::lock_guard lock(mutex_);
      if (keep->cancelled.empty()) keep->cancelled = std::string("superseded: ") + what + " was taken by a newer request";
      changed_.notify_all();
    };
  };
  run.head_grant = arbiter_.Acquire(Resource::kHead, "poke", preempted("the head"));
  run.arms_grant = arbiter_.Acquire(Resource::kArms, "poke", preempted("the arms"));
  gaze_.HoldAttention();
  if (Fixate(run)) {
    Locate(run);
    if (run.action == PokeAction::kWatch ? WatchForPoke(run) : Strike(run)) Collect(run);
  }
  End(run);
}

// Fixates the target as LookAt does, then holds the head still and takes a view of it.
bool PokeBehaviour::Fixate(Running& run) {
  gaze_.StartLook(run.target, [this, keep = run.shared_from_this()](const std::optional<GazeRequestError>& error,
                                                                   const LookProgress& at) {
    const std::lock_guard lock(mutex_);
    keep->issued = true;
    keep->issue_error = error;
    keep->issued_at = at;
    changed_.notify_all();
  });
  if (!WaitUntil(run, [&] {
        const std::lock_guard lock(mutex_);
        return run.issued;
      })) {
    return Stopped(run);
  }
  if (run.issue_error) return Outcome(run, PokeStage::kFailed, std::string("cannot look at the target: ") + run.issue_error->what());
  const LookProgress at = run.issued_at;
  const bool searches = std::holds_alternative<std::string>(run.target);
  if (!WaitUntil(run, [&] {
        const LookProgress now = gaze_.Progress();
        const bool settled = !now.moving && now.ticks > at.ticks + kSettleTicks;
        return searches ? now.searches_done > at.searches_done && settled : now.motions_done > at.motions_done || settled;
      }) ||
      !WaitRobotSeconds(run, options_.settle_s)) {
    return Stopped(run);
  }
  gaze_.HoldHeadStill(true);
  const double held_s = robot_.State().time_s;
  if (!WaitUntil(run, [&] {
        run.view = gaze_.LatestView();
        return run.view && run.view->time_s > held_s + options_.still_s;
      })) {
    return Stopped(run);
  }
  run.held = robot_.State();
  run.X_TorsoLeft = tracking::X_TorsoEye(options_.head, HeadAnglesOf(run.held), tracking::Side::kLeft);
  return true;
}

// Where the fixated point is: matched in the right eye and triangulated (on a plain face,
// at the depth of its edges).
void PokeBehaviour::Locate(Running& run) {
  const std::optional<tracking::StereoPoint> seen = tracking::StereoPointNear(
      options_.camera, options_.head, HeadAnglesOf(run.held), run.view->left_rgb, run.view->right_rgb, FixatedPixel(run),
      options_.stereo, options_.stereo_near, &run.locate_failure);
  if (!seen) return;
  run.target_Torso = seen->p_Torso;
  const std::lock_guard lock(mutex_);
  current_->target_Torso = seen->p_Torso;
}

Eigen::Vector2d PokeBehaviour::FixatedPixel(const Running& run) const {
  const bool tracking = run.view->tracker_state == tracking::TrackerState::kTracking;
  return tracking ? Eigen::Vector2d(run.view->target_px.x, run.view->target_px.y) : options_.camera.centre();
}

SegmentationStage::Watch PokeBehaviour::WatchFor(Running& run, const cv::Rect& box) {
  return {[this](double contact_s) {
            {
              const std::lock_guard lock(mutex_);
              current_->contact_s = contact_s;
            }
            Update(PokeStage::kContact, "contact: cutting the object out");
          },
          [this, &run](const WatchedPoke& watched) {
            const std::lock_guard lock(mutex_);
            run.watched = watched;
            changed_.notify_all();
          },
          box & cv::Rect(0, 0, options_.camera.width, options_.camera.height)};
}

// Plans the sweep and strikes, watching for contact where the sweep passes.
bool PokeBehaviour::Strike(Running& run) {
  if (!run.target_Torso) return Outcome(run, PokeStage::kFailed, "cannot tell how far the target is: " + run.locate_failure);
  const Eigen::Vector3d target = *run.target_Torso;
  ArmPath path;
  try {
    path = PlanPoke(options_.arm, target, run.action, ArmAnglesOf(run.held, tracking::ArmSide::kLeft),
                    ArmAnglesOf(run.held, tracking::ArmSide::kRight));
  } catch (const PokeUnreachable& error) {
    return Outcome(run, PokeStage::kFailed, error.what());
  }
  run.path = path;
  {
    const std::lock_guard lock(mutex_);
    current_->arm = SideName(path.side);
  }
  cv::Rect box;
  for (const Eigen::Vector3d& p : {target, path.sweep_to}) {  // from the target on: not where the flipper comes down
    if (const auto px = tracking::PointToPixel(options_.camera, run.X_TorsoLeft, p)) {
      const cv::Rect around(static_cast<int>(px->x()) - kWatchMarginPx, static_cast<int>(px->y()) - kWatchMarginPx,
                            2 * kWatchMarginPx, 2 * kWatchMarginPx);
      box = box.empty() ? around : (box | around);
    }
  }
  const SegmentationStage::Watch watch = WatchFor(run, box);
  // The watch begins once the flipper is down beside the target, still, a moment before
  // it sweeps: the apparent-motion model learns the scene with the arm in it, and the
  // arm's descent into view is not taken for a contact.
  const double watch_from_s = path.sweep_start_s - kWatchLeadS;
  {
    std::ostringstream what;
    what.precision(3);
    what << std::fixed << "the " << SideName(path.side) << " arm is on its way to (" << target.x() << ", "
         << target.y() << ", " << target.z() << ") m";
    if (path.short_of_target_m > 0) {
      what << ", at the edge of its reach: it strikes " << std::lround(path.short_of_target_m * 100) << " cm nearer its shoulder";
    }
    Update(PokeStage::kReaching, what.str());
  }
  run.arm_moved = true;
  Follow(run, std::move(path));
  bool segmenting = false, watching = false;
  if (!WaitUntil(run, [&] {
        if (!watching && run.path_s.load() >= watch_from_s) {
          watching = true;
          segmentation_.StartWatch(watch);
        }
        bool watched = false;
        {
          const std::lock_guard lock(mutex_);
          watched = run.watched && run.watched->final;
        }
        if (watched && !segmenting) {
          segmenting = true;
          Update(PokeStage::kSegmenting, "segmented: the arm retracts");
        }
        return run.path_done.load();
      })) {
    return Stopped(run);
  }
  const std::lock_guard lock(mutex_);
  if (!run.watched) {
    return Outcome(run, PokeStage::kFailed, "no contact: the flipper swept through the target and nothing near the fixation moved");
  }
  return true;
}

// Strikes nothing: holds still on the target until someone else pokes it (thesis 6.4).
bool PokeBehaviour::WatchForPoke(Running& run) {
  const Eigen::Vector2d at = FixatedPixel(run);
  segmentation_.StartWatch(WatchFor(run, cv::Rect(static_cast<int>(at.x()) - kWatchedTargetPx, static_cast<int>(at.y()) - kWatchedTargetPx,
                                                  2 * kWatchedTargetPx, 2 * kWatchedTargetPx)));
  const std::string waiting = std::to_string(std::lround(run.watch_s)) + " s of robot time";
  Update(PokeStage::kWatching, "holding still: watching for someone else to poke the target (up to " + waiting + ")");
  const double until_s = robot_.State().time_s + run.watch_s;
  if (!WaitUntil(run, [&] {
        {
          const std::lock_guard lock(mutex_);
          if (run.watched && run.watched->final) return true;
        }
        return robot_.State().time_s >= until_s;
      })) {
    return Stopped(run);
  }
  const std::lock_guard lock(mutex_);
  if (!run.watched) return Outcome(run, PokeStage::kFailed, "no contact: nobody poked the target in " + waiting + " of watching");
  return true;
}

// What the watch saw, into the record: the robot's, or someone else's if the robot's arm
// was not sweeping at the time.
bool PokeBehaviour::Collect(Running& run) {
  std::optional<WatchedPoke> watched;
  {
    const std::lock_guard lock(mutex_);
    watched = std::move(run.watched);
  }
  const bool theirs = run.action == PokeAction::kWatch || watched->contact_s < run.path_started_s + run.path.sweep_start_s;
  const segmentation::PokeSegmentation& object = watched->result.object;
  {
    const std::lock_guard lock(mutex_);
    PokeRecord& r = *current_;  // the frames and the evidence are kept even if the cut is refused
    r.who = theirs ? "other" : "robot";
    if (theirs) r.arm.clear();
    r.contact_s = watched->contact_s;
    r.before_rgb = watched->result.before_rgb;
    r.contact_rgb = watched->result.contact_rgb;
    r.evidence = cv::Mat::zeros(watched->result.contact_rgb.size(), CV_8UC1);
    if (!object.arm_evidence.empty()) r.evidence.setTo(128, object.arm_evidence);
    if (!object.object_evidence.empty()) r.evidence.setTo(255, object.object_evidence);
    r.segment_ms = watched->segment_ms;
    if (!object.mask.empty()) {
      r.features = segmentation::DescribeRegion(object.mask, watched->result.contact_rgb);
      r.mask = object.mask;
      r.manipulator_mask = watched->manipulator.mask;
    }
  }
  if (object.mask.empty()) return Outcome(run, PokeStage::kFailed, "the object could not be separated: " + object.refused);
  const std::string area = std::to_string(cv::countNonZero(object.mask)) + " px of object";
  if (theirs) return Outcome(run, PokeStage::kDone, "done: " + area + ", struck by someone else");
  // A figure that is mostly where the arm was in the contact frame, is the arm: the strike
  // moved nothing else. The arm is where the path sent it then; by now it has moved on.
  const cv::Mat arm = ArmSilhouette(options_.camera, run.X_TorsoLeft, options_.arm, run.path.side,
                                    run.path.At(watched->contact_s - run.path_started_s));
  const double on_arm = static_cast<double>(cv::countNonZero(object.mask & arm)) / cv::countNonZero(object.mask);
  if (on_arm > kMaxOnArm) {
    {
      const std::lock_guard lock(mutex_);
      current_->mask.release();
      current_->manipulator_mask.release();
      current_->features = {};
    }
    return Outcome(run, PokeStage::kFailed, "the moving figure is the robot's own arm (" +
                                                std::to_string(std::lround(100 * on_arm)) + "% of it): the strike moved nothing else");
  }
  return Outcome(run, PokeStage::kDone, "done: " + area);
}

void PokeBehaviour::End(Running& run) {
  segmentation_.StopWatch();
  if (run.arm_moved && run.end_stage != PokeStage::kDone && !run.path_done) {
    // Back to rest, whatever stopped the poke; a retract is not cancelled.
    Follow(run, PlanRetract(options_.arm, run.path, run.path_s, ArmAnglesOf(robot_.State(), run.path.side)));
    const auto retract_deadline = Clock::now() + std::chrono::seconds(10);
    while (!run.path_done && Clock::now() < retract_deadline) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  robot_.SetArmControl({});  // the arm keeps its last references: at rest
  gaze_.HoldHeadStill(false);
  const bool head_back = arbiter_.Release(Resource::kHead, run.head_grant);
  arbiter_.Release(Resource::kArms, run.arms_grant);
  if (head_back) {
    gaze_.ReleaseRequest();  // left alone after a poke, the robot looks around again
    gaze_.ResumeAttentionAfter(options_.attention_hold_s);
  }
  Finish(run, run.end_stage, run.end_message);
}

void PokeBehaviour::Finish(Running& run, PokeStage stage, const std::string& message) {
  PokeRecord record;
  {
    const std::lock_guard lock(mutex_);
    record = *current_;
  }
  record.stage = stage;
  record.message = message;
  record.finished_s = robot_.State().time_s;
  record.cycle_s = record.finished_s - record.started_s;
  // Shown finished only once it is stored and has taught what it teaches, so a client that
  // sees DONE finds its object in the object memory.
  const auto show = [&] {
    {
      const std::lock_guard lock(mutex_);
      current_->stage = record.stage;
      current_->message = record.message;
      current_->finished_s = record.finished_s;
      current_->cycle_s = record.cycle_s;
      ++version_;
      run.failure.clear();
    }
    changed_.notify_all();
  };
  if (run.idle && !run.arm_moved && stage != PokeStage::kDone) {
    GAZED_LOG(Info) << record.id() << " idle poke not made (not stored): " << message;
    return show();
  }
  try {
    store_.Save(record);
  } catch (const PokeStoreError& error) {
    record.message += std::string(" (not stored: ") + error.what() + ")";
    GAZED_LOG(Warn) << record.id() << ": " << error.what();
  }
  GAZED_LOG(Info) << record.id() << " " << PokeActionName(record.action) << ": " << PokeStageName(stage) << ", "
                  << record.message << " (" << record.cycle_s << " s of robot time)";
  if (on_finished_) on_finished_(record);
  show();
}

}  // namespace gazed
