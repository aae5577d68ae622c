#pragma once

#include <cmath>
#include <deque>
#include <optional>
#include <utility>
#include <string>

#include <Eigen/Geometry>

#include "common/units.h"
#include "tracking/gaze_geometry.h"
#include "tracking/head_geometry.h"

namespace gazed::tracking {

/// The head as measured at one control tick.
struct HeadState {
  double time_s = 0;
  JointAngles q{};                       ///< rad
  Eigen::Vector3d gyro_rad_s{0, 0, 0};   ///< head angular velocity in the head frame
};

/// Joint commands for the head: a position reference and its velocity, per joint.
struct HeadCommand {
  JointAngles position{};  ///< rad
  JointAngles velocity{};  ///< rad/s
};

/// What vision reports each frame (left eye dominant).
struct VisualFeedback {
  double time_s = 0;                    ///< when the frame was taken (it may arrive much later)
  double dt_s = 1.0 / 30;               ///< since the previous frame
  JointAngles q{};                      ///< joint angles when the frame was taken
  std::optional<Eigen::Vector2d> target_px;      ///< the tracked target in the left image
  std::optional<Eigen::Vector3d> target_Torso;   ///< the target triangulated from both eyes
  Eigen::Vector2d slip_px{0, 0};        ///< whole-image shift since the previous frame
};

enum class GazeMode {
  kHold,     ///< keep the gaze still: vestibulo-ocular and opto-kinetic reflexes
  kSaccade,  ///< ballistic: the eyes in flight to the target (the neck starts with them)
  kFixate,   ///< on a visual target: smooth pursuit, VOR, vergence; the neck finishes the
             ///< saccade's trajectory, then keeps turning the head towards the target
};

const char* GazeModeName(GazeMode mode);

/// Why the controller gave up on where it was sent (reported until the next request).
enum class GazeFailure {
  kNone,
  kSaccadeMissed,   ///< the eyes did not land within the saccade's time budget
  kHeldAtLimits,    ///< fixation wanted the eyes past their limits with the neck at its own
};

const char* GazeFailureName(GazeFailure failure);

/// Options of GazeController.
struct GazeControllerOptions {
  HeadGeometry geometry;            ///< see HeadGeometry::IsValid
  Pinhole camera;                   ///< see Pinhole::IsValid
  double eye_trajectory_s = 0.25;   ///< saccade duration of the eyes, > 0
  double neck_trajectory_s = 0.75;  ///< of the neck, >= eye_trajectory_s
  double vor_gain = 1.0;            ///< eye counter-rotation per head rotation, [0, 1.5]
  double okr_gain = 0.5;            ///< fraction of the measured slip velocity corrected, [0, 1]
  double pursuit_alpha = 0.5, pursuit_beta = 0.2;  ///< alpha-beta filter of the target, each [0, 1]
  double fixation_rate_per_s = 25;  ///< how fast the eyes close on the filtered target, > 0
  double vergence_rate_per_s = 10;  ///< how fast vergence closes on the target's depth, > 0
  /// A saccade is done when the eyes (neck) are this near their goal, > 0.
  double eyes_done_rad = Rad(0.1), neck_done_rad = Rad(0.5);
  double default_distance_m = 0.8;  ///< assumed depth when stereo has none, > 0
  bool drive_neck = true;           ///< false: the caller moves the neck (VOR tests)
  /// The joint ranges the gaze may use (inside the robot's own), > 0.
  double eye_limit_rad = Rad(40), neck_pan_limit_rad = Rad(85),
         neck_tilt_limit_rad = Rad(35);
  /// The neck and the eyes keep this far inside their ranges, and the neck goes nearer
  /// its limits only when the eyes cannot make up the rest; in [0, eye_limit_rad).
  double comfort_margin_rad = Rad(5);
  /// After the neck's trajectory, how long the eyes may take to land before the saccade
  /// is given up (kSaccadeMissed), > 0.
  double saccade_late_s = 0.5;
  /// How long fixation may want the eyes past their limits before it is given up
  /// (kHeldAtLimits), > 0.
  double held_at_limits_s = 1.0;

  /// True if every field is in range; else false naming each offending field, its value
  /// and its range in `error` (if not null).
  bool IsValid(std::string* error) const;
};

/// The eye movements of thesis 8.2 (figure 8-2) as one controller that turns targets and
/// vision into head joint commands; run it at the control rate (e.g. 1 kHz) and feed it
/// every frame. Channels add, as on Cog: conjunctive (saccade, pursuit, VOR, OKR) and
/// disjunctive (vergence). Not thread-safe.
class GazeController {
 public:
  using Options = GazeControllerOptions;

  /// Holds the pose `start`. @throws std::invalid_argument if !options.IsValid().
  GazeController(const Options& options, const HeadState& start);

  /// Run-time settings (iCub's gaze controller allows the same).
  /// @throws std::invalid_argument naming the value if out of range.
  void SetTrajectoryTimes(double eye_s, double neck_s);
  void SetVorGain(double gain);
  const Options& options() const { return options_; }

  /// A saccade to a point in the torso frame, starting at `state`.
  void Saccade(const HeadState& state, const Eigen::Vector3d& p_Torso);
  /// Fixate and pursue the visual target from now on (feed target_px every frame).
  void Fixate(const HeadState& state);
  /// Keep the gaze where it is.
  void Hold(const HeadState& state);
  /// Whether eyes and neck within their ranges can put `p_Torso` on both optical axes,
  /// starting from the head and neck tilt of `q`: what Saccade() may be asked for.
  bool Reachable(const JointAngles& q, const Eigen::Vector3d& p_Torso) const;
  /// While fixating, hold the eyes on the saccade's point by kinematics rather than by
  /// vision and the VOR: for a requested direction, where there is nothing to see.
  void set_hold_point(bool hold) { hold_point_ = hold; }

  void OnFrame(const VisualFeedback& frame);
  HeadCommand Update(const HeadState& state);

  GazeMode mode() const { return mode_; }
  /// When the current mode began (the robot clock of HeadState::time_s).
  double mode_since_s() const { return start_time_s_; }
  /// Of the last saccade: the eyes reached their target within eyes_done_rad (then the
  /// mode is fixate); the neck its goal within neck_done_rad. Stay true once reached.
  /// Eyes or a neck too late for their trajectory (kSaccadeMissed) are done once they
  /// come that near where they are meant to be after all.
  bool eyes_done() const { return eyes_done_; }
  bool neck_done() const { return neck_done_; }
  /// Set when the controller gives up on the last request (see GazeFailure); cleared by
  /// the next Saccade(), Fixate() or Hold().
  GazeFailure failure() const { return failure_; }
  /// Where the saccade goes, or the last one went (torso frame).
  const Eigen::Vector3d& fixation_point() const { return point_; }

 private:
  struct Eyes {
    double tilt = 0, pan = 0, vergence = 0;  ///< pan of the left eye; vergence = left - right
  };
  static Eyes EyesOf(const JointAngles& q);
  static Eyes EyesOf(const EyeAngles& angles);
  /// The largest difference of tilt, left pan or right pan.
  static double EyeError(const Eyes& a, const Eyes& b);
  Eigen::Vector2d VorRate(const HeadState& state) const;  // (tilt, pan) rad/s
  /// The pursuit goal (tilt, pan) as it was at `time_s`, from the last half second.
  Eigen::Vector2d GoalAt(double time_s) const;
  void Start(GazeMode mode, const HeadState& state);
  /// Neck angle for a gaze that needs `needed` of it, within +-`limit` (see comfort_margin_rad).
  double NeckGoal(double needed, double limit) const;
  HeadCommand Command(const HeadState& state, double dt_s);

  Options options_;
  GazeMode mode_ = GazeMode::kHold;
  double last_time_s_ = 0, start_time_s_ = 0, neck_start_s_ = 0;
  Eyes eyes_ref_, eyes_start_, goal_;
  Eigen::Vector2d target_rate_{0, 0};  // (tilt, pan) rad/s of the target, head-relative
  Eigen::Vector2d okr_rate_{0, 0};
  double neck_ref_[2] = {0, 0}, neck_start_[2] = {0, 0}, neck_goal_[2] = {0, 0};
  double head_tilt_ = 0, head_roll_ = 0;
  Eigen::Vector3d point_{0, 0, 0};
  bool eyes_done_ = true, neck_done_ = true, neck_moving_ = false;
  bool hold_point_ = false;
  GazeFailure failure_ = GazeFailure::kNone;
  std::deque<std::pair<double, Eigen::Vector2d>> goal_history_;  // (time, tilt and pan) per tick
  double held_since_s_ = -1;  // fixation has wanted the eyes past their limits since then
  JointAngles last_position_{};
};

}  // namespace gazed::tracking
