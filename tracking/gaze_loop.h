#pragma once

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include "common/units.h"
#include "tracking/attention.h"
#include "tracking/controller_mirror.h"
#include "tracking/egomap.h"
#include "tracking/gaze_controller.h"
#include "tracking/gaze_link.h"
#include "tracking/stereo_point.h"
#include "tracking/tracker.h"

namespace gazed::tracking {

/// The target name of the person attention follows (LookAtPerson, the face found).
inline constexpr const char* kPersonTarget = "person";

/// Both eye images of one instant with the joint angles they were taken at.
struct StereoFrame {
  cv::Mat left_rgb, right_rgb;  ///< CV_8UC3 RGB, the camera's size
  HeadState head;               ///< when the frames were taken
};

/// How a refixation (of an egomap entry, or of the person) ended. kGivenUp: the gaze gave
/// up before it could look (LoopResult::lost says why).
enum class Refixation { kNone, kFound, kAbsent, kGivenUp };

/// What one frame of the loop did.
struct LoopResult {
  AttentionResult attention;
  TrackResult track;
  std::optional<Eigen::Vector3d> target_Torso;  ///< triangulated from both eyes
  Eigen::Vector2d slip_px{0, 0};                ///< whole-image shift since the last frame
  bool saccade_started = false;
  Refixation refixation = Refixation::kNone;
  Refixation person = Refixation::kNone;        ///< how a look for the person ended
  bool social_glance = false;                   ///< the gaze set off to look for the person
  std::string target;                           ///< id of the tracked target, "" if none
  /// Set on the frame the loop gave up on a target: its id and why (out of reach, held at
  /// the joint limits, or the tracker lost it). A target the
  /// tracker lost keeps its id in `target` until the next one.
  std::optional<std::pair<std::string, std::string>> lost;
  /// Set on a frame whose write to the egomap failed (a full disk, a lost file, an entry
  /// dropped meanwhile): what failed. The rest of the result stands, a search's end too.
  std::optional<std::string> egomap_error;
};

/// Options of GazeLoop.
struct GazeLoopOptions {
  GazeController::Options controller;         ///< see GazeControllerOptions::IsValid
  Attention::Options attention;               ///< see AttentionOptions::IsValid
  Tracker::Options tracker;                   ///< see TrackerOptions::IsValid
  /// The tracked point's depth, by the matcher the poke uses, out to the person across the
  /// table. Not nearer than 0.3 m: from 0.15 m, GazeLatencyTest's soak held a joint at its
  /// limit for 11 s. See StereoPointOptions::IsValid.
  StereoPointOptions stereo{.near_m = 0.3, .far_m = 4.0};
  bool follow_attention = true;               ///< saccade to the attention locus when it switches
  double catch_up_saccade_rad = Rad(6); ///< pursuit errors beyond this trigger a saccade, > 0
  double min_fixation_s = 0.3;                ///< attention moves gaze on only after this long, >= 0
  double present_similarity = 0.5;            ///< histogram match that counts as "still there", [0, 1]
  int search_radius_px = 60;                  ///< local search after a refixation saccade, > 0
  /// Social gaze (thesis 8.3): with no face seen for this long, attention's gaze glances
  /// where the person was last seen; 0 never glances. >= 0.
  double social_glance_s = 20;
  /// Where a person is expected before one has been seen: across the table, near eye level
  /// (torso frame, from the left eye, social_distance_m away, > 0). Azimuth in [-pi, pi],
  /// elevation in [-pi/2, pi/2].
  GazeDirection social_direction{0, 0};
  double social_distance_m = 1.5;
  double face_width_m = 0.15;                 ///< a detected face's width in the world gives its distance, > 0
  /// A look for the person waits this long for a frontal face (a head turned aside hides it); > 0.
  double person_search_s = 3;
  /// Names what a fixation is on, for the egomap (recognition, thesis 5.3): the left image
  /// and the fixated pixel give the id of the known object there, or "" if none is; a
  /// fixation it names is filed under that id rather than a new anonymous one. Empty:
  /// every new fixation is anonymous.
  using Identify = std::function<std::string(const cv::Mat& left_rgb, cv::Point px)>;
  Identify identify;
  /// A fixation filed anonymously is asked about again every identify_every frames, this
  /// many more times, while it is tracked: recognition may miss an object on one frame and
  /// find it on the next. [0, 100] and [1, 100].
  int identify_tries = 6;
  int identify_every = 5;
  /// Finds a named egomap entry (a recognised object) in the left image, for a refixation
  /// (thesis 8.6: once there, recognition locates the object): its pixel, or none if it
  /// is not seen. Empty, or none found: the entry's colours are searched for near where
  /// it was.
  using Locate = std::function<std::optional<cv::Point>(const cv::Mat& left_rgb, const std::string& id)>;
  Locate locate;

  /// True if every field is in range; else false naming each offending field, its value
  /// and its range in `error` (if not null).
  bool IsValid(std::string* error) const;
};

/// The perception half of figure 8-1's loop at frame rate: attention, then the tracker
/// (which every gaze influence goes through), stereo for depth and vergence, then what the
/// gaze controller is to do, posted on a GazeLink to the controller half (GazeControl,
/// at the control rate, on its own thread if need be); sightings go into the egomap.
/// Not thread-safe: one perception thread.
class GazeLoop {
 public:
  using Options = GazeLoopOptions;

  /// `egomap` may be null (no spatial memory); it and `link` must outlive the loop.
  /// Make the GazeControl on `link` first. @throws std::invalid_argument if !options.IsValid().
  GazeLoop(const Options& options, const HeadState& start, Egomap* egomap, GazeLink* link);

  /// One frame: returns what attention, the tracker and the controller did with it. An
  /// egomap that cannot be written is LoopResult::egomap_error, not a lost frame.
  LoopResult OnFrame(const StereoFrame& frame);

  /// Requests (the one entry point with attention: all go through the tracker).
  /// Requests start from the head state of the controller's last tick.
  /// Look at pixel `uv` of the last left frame. @pre a frame has been seen.
  void LookAtPixel(const Eigen::Vector2d& uv);
  /// Look along a torso-frame direction (a point 20 m away: as good as at infinity).
  void LookAtDirection(const GazeDirection& direction);
  /// Refixate an egomap entry: turn to where it was last seen, then search locally for its
  /// colours; found -> tracked and re-recorded, not found -> marked absent.
  void Refixate(const EgomapEntry& entry);
  /// A requested target is held while it is tracked; this ends that: attention leads the
  /// gaze on from it as from one of its own (a poke is over).
  void ReleaseRequest() { tracker_.HandToAttention(); }
  /// Look for the person: turn to where a face was last seen (else `social_direction`), then
  /// track the face found there as "person", or report it absent (LoopResult::person).
  void LookAtPerson();
  /// Where a face was last seen (torso frame) and when, if ever.
  struct Sighting {
    Eigen::Vector3d p_Torso;
    double time_s;
  };
  const std::optional<Sighting>& person() const { return person_; }

  Attention& attention() { return attention_; }
  Tracker& tracker() { return tracker_; }
  /// Whether attention may steer the gaze (off while a request is carried out).
  void set_follow_attention(bool follow) { options_.follow_attention = follow; }
  /// The controller as this half sees it; its setters post to the controller half.
  ControllerMirror& controller() { return controller_; }
  const std::string& target() const { return target_; }
  /// Whether a stereo pair has been processed: a pixel or a face has something to refer to.
  bool has_frame() const { return !last_.left_rgb.empty(); }

 private:
  /// False (and no target) if the tracker finds nothing to track at `uv`.
  bool CommitTarget(const cv::Point2d& uv, TargetSource source, const std::string& id);
  /// Drops the target and holds the gaze where it is, reporting why in `result`.
  void Abandon(const std::string& why, LoopResult* result);
  /// A saccade to `p_Torso` if the head can reach it; else the target is abandoned.
  bool SaccadeOrAbandon(const Eigen::Vector3d& p_Torso, LoopResult* result);
  void SetHoldingDirection(bool holding);
  std::optional<Eigen::Vector3d> Stereo(const StereoFrame& frame, const cv::Point2d& left_uv) const;
  Eigen::Vector3d PointAt(const JointAngles& q, const Eigen::Vector2d& uv,
                          const std::optional<Eigen::Vector3d>& stereo) const;
  void SearchLocally(const StereoFrame& frame, LoopResult* result);
  /// Where the person is expected: the last face seen, else the social direction.
  Eigen::Vector3d PersonPoint() const;
  /// The face nearest the image centre (attention's, or a magnified look at the middle of
  /// the image) becomes the target "person", if there is one.
  void SeekPerson(const StereoFrame& frame, LoopResult* result);
  /// Notes where the largest of `faces` is (its distance from its size).
  void SeeFaces(const StereoFrame& frame, const std::vector<cv::Rect>& faces);
  /// Turns to PersonPoint() and holds there while a face is looked for.
  void LookForPerson(TargetSource source);
  /// The head at the controller's last tick.
  const HeadState& now() const { return controller_.head(); }

  Options options_;
  Attention attention_;
  Tracker tracker_;
  ControllerMirror controller_;
  Egomap* egomap_;
  StereoFrame last_;
  cv::Mat last_grey_;
  bool recorded_ = false;          // the current target's sighting is in the egomap
  int identify_left_ = 0, identify_wait_ = 0;  // asks left about an anonymous sighting, frames to the next
  int next_target_ = 1;
  double saccade_end_s_ = -1e9;     // when the eyes last landed
  double target_distance_m_ = 0.8;  // from the left eye, for predicting the target's image motion
  std::string target_;
  std::optional<EgomapEntry> refixating_;
  bool holding_direction_ = false;  // fixating a requested direction: no visual target, yet not a hold
  std::optional<Sighting> person_;
  std::optional<TargetSource> seeking_person_;  // a look for the person on its way: a glance or a request
  double last_glance_s_;                        // when a face was last seen or looked for
  double search_since_s_ = 0;  // when the current refixation or look for the person set off
};

}  // namespace gazed::tracking
