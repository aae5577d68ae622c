#include "tracking/gaze_loop.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "common/option_checks.h"

namespace gazed::tracking {
namespace {

// A direction is a point at infinity: at 20 m the parallax of the eyes' ~0.1 m lever arm
// about the neck stays under 0.3 deg, where at the default 0.8 m it reached 5 deg.
constexpr double kDirectionDistanceM = 20.0;

Eigen::Vector2d Centre(const cv::Rect& r) { return {r.x + r.width / 2.0, r.y + r.height / 2.0}; }

const GazeLoopOptions& Checked(const GazeLoopOptions& options) {
  if (std::string error; !options.IsValid(&error)) throw std::invalid_argument("gaze loop options: " + error);
  return options;
}

}  // namespace

bool GazeLoopOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.Nested("controller", controller);
  check.Nested("attention", attention);
  check.Nested("tracker", tracker);
  check.Nested("stereo", stereo);
  check.Positive("catch_up_saccade_rad", catch_up_saccade_rad);
  check.AtLeast("min_fixation_s", min_fixation_s, 0);
  check.InRange("present_similarity", present_similarity, 0.0, 1.0);
  check.Positive("search_radius_px", search_radius_px);
  check.AtLeast("social_glance_s", social_glance_s, 0);
  check.Require(social_direction.azimuth_rad >= -M_PI && social_direction.azimuth_rad <= M_PI,
                "social_direction.azimuth_rad", social_direction.azimuth_rad, "in [-pi, pi]");
  check.Require(social_direction.elevation_rad >= -M_PI / 2 && social_direction.elevation_rad <= M_PI / 2,
                "social_direction.elevation_rad", social_direction.elevation_rad, "in [-pi/2, pi/2]");
  check.Positive("social_distance_m", social_distance_m);
  check.Positive("face_width_m", face_width_m);
  check.Positive("person_search_s", person_search_s);
  check.InRange("identify_tries", identify_tries, 0, 100);
  check.InRange("identify_every", identify_every, 1, 100);
  return check.Done(error);  // follow_attention: either way
}

GazeLoop::GazeLoop(const Options& options, const HeadState& start, Egomap* egomap, GazeLink* link)
    : options_(Checked(options)), attention_(options.attention), tracker_(options.tracker),
      controller_(options.controller, start, link), egomap_(egomap), last_glance_s_(start.time_s) {
  controller_.Sync();
}

void GazeLoop::SetHoldingDirection(bool holding) {
  holding_direction_ = holding;
  controller_.set_hold_point(holding);
}

bool GazeLoop::CommitTarget(const cv::Point2d& uv, TargetSource source, const std::string& id) {
  SetHoldingDirection(false);
  recorded_ = false;
  if (!tracker_.Commit(last_.left_rgb, uv, source)) {
    target_.clear();
    return false;
  }
  target_ = id.empty() ? "target-" + std::to_string(next_target_++) : id;
  return true;
}

void GazeLoop::Abandon(const std::string& why, LoopResult* result) {
  result->lost.emplace(target_, why);
  if (refixating_) result->refixation = Refixation::kGivenUp;
  if (seeking_person_) result->person = Refixation::kGivenUp;
  refixating_.reset();
  seeking_person_.reset();
  tracker_.Release();
  target_.clear();
  SetHoldingDirection(false);
  controller_.Hold();
}

bool GazeLoop::SaccadeOrAbandon(const Eigen::Vector3d& p_Torso, LoopResult* result) {
  if (!controller_.Reachable(now().q, p_Torso)) {
    Abandon("out of reach", result);
    return false;
  }
  controller_.Saccade(p_Torso);
  return true;
}

Eigen::Vector3d GazeLoop::PointAt(const JointAngles& q, const Eigen::Vector2d& uv,
                                  const std::optional<Eigen::Vector3d>& stereo) const {
  if (stereo) return *stereo;
  const GazeController::Options& c = controller_.options();
  return X_TorsoEye(c.geometry, q, Side::kLeft) * (c.default_distance_m * c.camera.Ray(uv));
}

std::optional<Eigen::Vector3d> GazeLoop::Stereo(const StereoFrame& frame, const cv::Point2d& left_uv) const {
  const GazeController::Options& c = controller_.options();
  const std::optional<StereoPoint> p = StereoPointAt(c.camera, c.geometry, frame.head.q, frame.left_rgb, frame.right_rgb,
                                                     Eigen::Vector2d(left_uv.x, left_uv.y), options_.stereo);
  if (!p) return std::nullopt;
  return p->p_Torso;
}

void GazeLoop::LookAtPixel(const Eigen::Vector2d& uv) {
  controller_.Sync();
  refixating_.reset();
  seeking_person_.reset();
  const bool textured = CommitTarget(cv::Point2d(uv.x(), uv.y()), TargetSource::kRequest, "");
  // Stereo matches the tracker's template, so a featureless patch has no depth either.
  const std::optional<Eigen::Vector3d> stereo =
      textured ? Stereo(last_, cv::Point2d(uv.x(), uv.y())) : std::optional<Eigen::Vector3d>();
  controller_.Saccade(PointAt(last_.head.q, uv, stereo));
  // Nothing to track there: hold the place itself, as for a requested direction.
  if (!textured) SetHoldingDirection(true);
}

void GazeLoop::LookAtDirection(const GazeDirection& direction) {
  controller_.Sync();
  refixating_.reset();
  seeking_person_.reset();
  tracker_.Release();
  target_.clear();
  const GazeController::Options& c = controller_.options();
  const Eigen::Vector3d eye = X_TorsoEye(c.geometry, now().q, Side::kLeft).translation();
  controller_.Saccade(eye + kDirectionDistanceM * UnitVector(direction));
  SetHoldingDirection(true);
}

void GazeLoop::Refixate(const EgomapEntry& entry) {
  controller_.Sync();
  seeking_person_.reset();
  SetHoldingDirection(false);
  tracker_.Release();
  refixating_ = entry;
  target_ = entry.target;
  search_since_s_ = now().time_s;
  const Eigen::Vector3d origin = egomap_ ? egomap_->options().origin_Torso : Egomap::Options().origin_Torso;
  controller_.Saccade(entry.Point(origin));
}

void GazeLoop::LookAtPerson() {
  controller_.Sync();
  LookForPerson(TargetSource::kRequest);
}

void GazeLoop::LookForPerson(TargetSource source) {
  refixating_.reset();
  tracker_.Release();
  target_.clear();
  seeking_person_ = source;
  search_since_s_ = last_glance_s_ = now().time_s;
  controller_.Saccade(PersonPoint());
  SetHoldingDirection(true);  // hold the place, not a target, while a face is looked for
}

Eigen::Vector3d GazeLoop::PersonPoint() const {
  if (person_) return person_->p_Torso;
  const GazeController::Options& c = controller_.options();
  const Eigen::Vector3d eye = X_TorsoEye(c.geometry, now().q, Side::kLeft).translation();
  return eye + options_.social_distance_m * UnitVector(options_.social_direction);
}

void GazeLoop::SeeFaces(const StereoFrame& frame, const std::vector<cv::Rect>& faces) {
  if (faces.empty()) return;
  const cv::Rect face = *std::max_element(faces.begin(), faces.end(),
                                          [](const cv::Rect& a, const cv::Rect& b) { return a.area() < b.area(); });
  const GazeController::Options& c = controller_.options();
  const Eigen::Vector2d uv = Centre(face);
  const double distance = c.camera.fx * options_.face_width_m / face.width;
  person_ = Sighting{X_TorsoEye(c.geometry, frame.head.q, Side::kLeft) * (distance * c.camera.Ray(uv)),
                     frame.head.time_s};
  last_glance_s_ = std::max(last_glance_s_, frame.head.time_s);
}

void GazeLoop::SeekPerson(const StereoFrame& frame, LoopResult* result) {
  const GazeController::Options& c = controller_.options();
  const TargetSource source = *seeking_person_;
  std::vector<cv::Rect> faces = result->attention.faces;
  const cv::Rect middle(c.camera.width / 6, c.camera.height / 6, c.camera.width * 2 / 3, c.camera.height * 2 / 3);
  for (const cv::Rect& face : attention_.faces().DetectMagnified(frame.left_rgb, middle, 2)) faces.push_back(face);
  SeeFaces(frame, faces);
  if (faces.empty()) {
    if (frame.head.time_s < search_since_s_ + c.eye_trajectory_s + options_.person_search_s) return;  // a few frames more
    seeking_person_.reset();
    result->person = Refixation::kAbsent;
    if (source == TargetSource::kAttention) SetHoldingDirection(false);  // attention takes over again
    return;
  }
  const Eigen::Vector2d centre = c.camera.centre();
  auto off_centre = [&](const cv::Rect& f) { return (Centre(f) - centre).norm(); };
  const cv::Rect face = *std::min_element(faces.begin(), faces.end(),
                                          [&](const cv::Rect& a, const cv::Rect& b) { return off_centre(a) < off_centre(b); });
  const Eigen::Vector2d uv = Centre(face);
  const cv::Point2d pixel(uv.x(), uv.y());
  seeking_person_.reset();
  if (!CommitTarget(pixel, source, kPersonTarget)) {
    result->person = Refixation::kAbsent;
    return;
  }
  result->person = Refixation::kFound;
  if (std::atan(off_centre(face) / c.camera.fx) > options_.catch_up_saccade_rad) {
    SaccadeOrAbandon(PointAt(frame.head.q, uv, Stereo(frame, pixel)), result);
  }
}

void GazeLoop::SearchLocally(const StereoFrame& frame, LoopResult* result) {
  const GazeController::Options& c = controller_.options();
  const Eigen::Isometry3d X_L = X_TorsoEye(c.geometry, frame.head.q, Side::kLeft);
  const std::string& id = refixating_->target;
  const std::optional<cv::Point> located =
      options_.locate && !Egomap::IsAnonymous(id) ? options_.locate(frame.left_rgb, id) : std::nullopt;
  const Eigen::Vector2d expected = located ? Eigen::Vector2d(located->x, located->y)
                                           : PointToPixel(c.camera, X_L, controller_.fixation_point()).value_or(c.camera.centre());
  const int r = options_.search_radius_px;
  const cv::Rect window(static_cast<int>(expected.x()) - r, static_cast<int>(expected.y()) - r, 2 * r + 1, 2 * r + 1);
  // Recognised: tracked where it is seen or, on a patch too plain to track, where its
  // colours are near there; else its colours near where it was, if alike enough.
  std::optional<HistogramMatch> match;
  if (located && CommitTarget(*located, TargetSource::kEgomap, id)) {
    match = HistogramMatch{*located, 1.0};
  } else {
    match = FindByHistogram(frame.left_rgb, refixating_->histogram, window, options_.tracker.template_px);
    if (match && match->similarity < options_.present_similarity && !located) match.reset();
    if (match && !CommitTarget(match->pixel, TargetSource::kEgomap, id)) match.reset();
  }
  if (match) {
    const Eigen::Vector2d uv(match->pixel.x, match->pixel.y);
    result->refixation = Refixation::kFound;
    refixating_.reset();
    // Near the fovea the running saccade ends in fixation on it; farther needs a new one.
    if (std::atan((uv - c.camera.centre()).norm() / c.camera.fx) > options_.catch_up_saccade_rad) {
      SaccadeOrAbandon(PointAt(frame.head.q, uv, Stereo(frame, match->pixel)), result);
    }
    return;
  }
  if (egomap_ != nullptr) {
    try {
      egomap_->MarkAbsent(refixating_->target, frame.head.time_s);
    } catch (const EgomapError& error) {
      result->egomap_error = error.what();  // the search has ended all the same
    }
  }
  tracker_.Release();
  target_.clear();
  controller_.Hold();
  result->refixation = Refixation::kAbsent;
  refixating_.reset();
}

LoopResult GazeLoop::OnFrame(const StereoFrame& frame) {
  controller_.Sync();
  const GazeController::Options& c = controller_.options();
  const bool first = last_.left_rgb.empty();
  const Eigen::Isometry3d X_now = X_TorsoEye(c.geometry, frame.head.q, Side::kLeft);
  const Eigen::Isometry3d X_before = first ? X_now : X_TorsoEye(c.geometry, last_.head.q, Side::kLeft);
  const double dt = first ? 1.0 / 30 : std::max(1e-3, frame.head.time_s - last_.head.time_s);
  const Eigen::Vector2d centre = c.camera.centre();
  const Eigen::Matrix3d ego_motion = EgoMotion(c.camera, X_before, X_now);
  // The tracker's search starts where the eye's own motion carries its target, parallax
  // included at the target's last known distance.
  const Eigen::Vector2d from(tracker_.pixel().x, tracker_.pixel().y);
  const Eigen::Vector2d shift = PredictPixel(c.camera, X_before, X_now, from, target_distance_m_) - from;
  const cv::Point2d predicted_shift(shift.x(), shift.y());
  last_ = {frame.left_rgb.clone(), frame.right_rgb.clone(), frame.head};

  LoopResult result;
  const bool had_target = tracker_.state() == TrackerState::kTracking || tracker_.state() == TrackerState::kSlipping;
  const cv::Point2d attended = tracker_.pixel() + predicted_shift;
  result.attention = attention_.Update(frame.left_rgb, ego_motion, X_now, dt, had_target ? &attended : nullptr);
  SeeFaces(frame, result.attention.faces);
  // Slip: the raw motion of the whole image, at half size (what the opto-kinetic response sees).
  cv::Mat grey;
  cv::cvtColor(frame.left_rgb, grey, cv::COLOR_RGB2GRAY);
  cv::resize(grey, grey, grey.size() / 2, 0, 0, cv::INTER_AREA);
  grey.convertTo(grey, CV_32F);
  if (!last_grey_.empty()) {
    const cv::Point2d slip = cv::phaseCorrelate(last_grey_, grey);
    result.slip_px = 2 * Eigen::Vector2d(slip.x, slip.y);
  }
  last_grey_ = grey;

  if (controller_.failure() == GazeFailure::kSaccadeMissed) {
    controller_.Fixate();  // late, not lost: fixation takes the eyes on (a search looks where they got to)
  } else if (controller_.failure() != GazeFailure::kNone) {
    Abandon(GazeFailureName(controller_.failure()), &result);
  }
  // Saccadic suppression: attention does not steer while the eyes are in flight, nor
  // before a fixation has lasted its minimum (unless the target is gone).
  if (controller_.mode() == GazeMode::kSaccade) saccade_end_s_ = frame.head.time_s;
  const bool target_gone = tracker_.state() == TrackerState::kIdle || tracker_.state() == TrackerState::kLost;
  const bool attention_may_steer = options_.follow_attention && !refixating_ && !seeking_person_ &&
                                   controller_.mode() != GazeMode::kSaccade &&
                                   (target_gone || frame.head.time_s - saccade_end_s_ >= options_.min_fixation_s) &&
                                   (tracker_.state() == TrackerState::kIdle || tracker_.source() == TargetSource::kAttention);
  const bool may_reacquire = options_.follow_attention && !refixating_ && !seeking_person_ && result.attention.salient;
  result.track = tracker_.Update(frame.left_rgb, predicted_shift, may_reacquire ? &result.attention.locus : nullptr);
  if (result.track.loss != TrackLoss::kNone) result.lost.emplace(target_, TrackLossName(result.track.loss));
  if (result.track.reacquired) {
    target_ = "target-" + std::to_string(next_target_++);
    SetHoldingDirection(false);
  }
  // Search as soon as the eyes have arrived, or were late (the neck may still be catching
  // up), in a frame taken after they could have: an earlier one shows where they were.
  const bool eyes_arrived = controller_.mode() != GazeMode::kSaccade && frame.head.time_s >= search_since_s_ + c.eye_trajectory_s;
  if (refixating_ && eyes_arrived) SearchLocally(frame, &result);
  if (seeking_person_ && eyes_arrived) SeekPerson(frame, &result);
  const bool glance_due = options_.social_glance_s > 0 && frame.head.time_s - last_glance_s_ >= options_.social_glance_s;
  if (attention_may_steer && !result.track.reacquired && glance_due) {
    LookForPerson(TargetSource::kAttention);
    result.social_glance = true;
  } else if (attention_may_steer && !result.track.reacquired && result.attention.switched) {
    CommitTarget(result.attention.locus, TargetSource::kAttention, "");
    result.track = tracker_.Update(frame.left_rgb, cv::Point2d(0, 0));
  }

  VisualFeedback feedback;
  feedback.time_s = frame.head.time_s;
  feedback.dt_s = dt;
  feedback.q = frame.head.q;
  feedback.slip_px = result.slip_px;
  const bool on_target = tracker_.state() == TrackerState::kTracking || tracker_.state() == TrackerState::kSlipping;
  if (on_target) {
    const Eigen::Vector2d uv(tracker_.pixel().x, tracker_.pixel().y);
    result.target_Torso = Stereo(frame, tracker_.pixel());
    target_distance_m_ = result.target_Torso ? (*result.target_Torso - X_now.translation()).norm() : c.default_distance_m;
    feedback.target_px = uv;
    feedback.target_Torso = result.target_Torso;
    const double off_axis = std::atan((uv - centre).norm() / c.camera.fx);
    const bool new_target = result.track.reacquired || (result.attention.switched && attention_may_steer);
    // A frame taken before this fixation began shows where the eyes were, not an error.
    const bool catch_up = off_axis > options_.catch_up_saccade_rad && frame.head.time_s >= controller_.mode_since_s();
    if (controller_.mode() != GazeMode::kSaccade && (new_target || catch_up)) {
      result.saccade_started = SaccadeOrAbandon(PointAt(frame.head.q, uv, result.target_Torso), &result);
    } else if (controller_.mode() == GazeMode::kHold) {
      controller_.Fixate();
    }
    const bool fixated = controller_.mode() == GazeMode::kFixate && controller_.eyes_done();
    const bool ask_again = recorded_ && identify_left_ > 0 && --identify_wait_ <= 0;
    if (egomap_ != nullptr && !target_.empty() && fixated && (!recorded_ || ask_again)) {
      // Filed under the object's name if recognition knows what is there; a named entry
      // takes the place of the anonymous one just filed.
      const std::string seen = options_.identify ? options_.identify(frame.left_rgb, cv::Point(cvRound(uv.x()), cvRound(uv.y()))) : "";
      bool filed = true;
      if (!recorded_ || !seen.empty()) {
        const int s = options_.tracker.template_px;
        const cv::Rect box(static_cast<int>(uv.x()) - s / 2, static_cast<int>(uv.y()) - s / 2, s, s);
        try {
          target_ = egomap_->Record(seen.empty() ? target_ : seen, PointAt(frame.head.q, uv, result.target_Torso),
                                    frame.head.time_s, ColourHistogram::Of(frame.left_rgb, box));
        } catch (const EgomapError& error) {
          result.egomap_error = error.what();  // filed at a later frame
          filed = false;
        }
      }
      if (filed) {
        identify_left_ = seen.empty() && options_.identify ? (recorded_ ? identify_left_ - 1 : options_.identify_tries) : 0;
        identify_wait_ = options_.identify_every;
        recorded_ = true;
      }
    }
  } else if (!refixating_ && !holding_direction_ && controller_.mode() == GazeMode::kFixate) {
    controller_.Hold();
  }
  controller_.OnFrame(feedback);
  result.target = target_;
  return result;
}

}  // namespace gazed::tracking
