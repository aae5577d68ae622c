// GazeStage's requests: the checks a look gets before anything moves, the look itself on
// the perception worker, attention held and resumed, and the run-time settings.
#include <algorithm>
#include <cmath>
#include <future>
#include <iomanip>
#include <limits>
#include <sstream>

#include "common/units.h"
#include "service/stages/gaze_stage.h"

namespace gazed {
namespace {

// The number at the end of an id ("target-12" -> 12), or -1.
long IdNumber(const std::string& id) {
  const size_t digits = id.find_last_not_of("0123456789") + 1;
  return digits < id.size() && id.size() - digits <= 9 ? std::stol(id.substr(digits)) : -1;
}

/// NOT_FOUND for an egomap id: names the few known ids nearest it, not all of them.
std::string UnknownEntryMessage(const std::string& id, const std::vector<tracking::EgomapEntry>& entries) {
  constexpr size_t kNamed = 5;
  if (entries.empty()) return "no egomap entry '" + id + "' (the egomap is empty: nothing has been fixated yet)";
  std::vector<std::string> ids;
  for (const auto& e : entries) ids.push_back(e.target);
  const long wanted = IdNumber(id);
  std::sort(ids.begin(), ids.end(), [&](const std::string& a, const std::string& b) {
    return std::make_pair(std::labs(IdNumber(a) - wanted), IdNumber(a)) < std::make_pair(std::labs(IdNumber(b) - wanted), IdNumber(b));
  });
  std::string named;
  for (size_t i = 0; i < std::min(kNamed, ids.size()); ++i) named += (i > 0 ? ", " : "") + ids[i];
  return "no egomap entry '" + id + "' (" + std::to_string(entries.size()) + " entries; nearest: " + named +
         "; gazectl egomap lists them all)";
}

}  // namespace

void GazeStage::CheckLook(const LookTarget& target) const {
  using Code = GazeRequestError::Code;
  const tracking::GazeControllerOptions c = loop_options_.controller;
  if (const auto* uv = std::get_if<Eigen::Vector2d>(&target)) {
    if (!uv->allFinite() || uv->x() < 0 || uv->y() < 0 || uv->x() > c.camera.width - 1 || uv->y() > c.camera.height - 1) {
      std::ostringstream message;
      message << "pixel (" << uv->x() << ", " << uv->y() << ") is not in the " << c.camera.width << "x"
              << c.camera.height << " image";
      throw GazeRequestError(Code::kInvalid, message.str(), "pixel");
    }
  } else if (const auto* d = std::get_if<tracking::GazeDirection>(&target)) {
    if (!std::isfinite(d->azimuth_rad) || !std::isfinite(d->elevation_rad))
      throw GazeRequestError(Code::kInvalid, "azimuth and elevation must be finite numbers of degrees", "direction");
    const tracking::JointAngles q = Now().q;
    const Eigen::Vector3d eye = tracking::X_TorsoEye(c.geometry, q, tracking::Side::kLeft).translation();
    if (!tracking::GazeController(c, Now()).Reachable(q, eye + 20.0 * tracking::UnitVector(*d))) {
      // Elevation is positive up, tilt positive down; the head's own tilt is fixed.
      const double head_tilt = q[static_cast<size_t>(tracking::Joint::kHeadTilt)];
      std::ostringstream message;
      message << std::fixed << std::setprecision(1) << "direction (azimuth " << Deg(d->azimuth_rad) << ", elevation "
              << Deg(d->elevation_rad) << " deg) is out of the head's reach: azimuth within about +-"
              << Deg(c.neck_pan_limit_rad + c.eye_limit_rad) << ", elevation from about "
              << -Deg(c.neck_tilt_limit_rad + head_tilt + c.eye_limit_rad) << " to "
              << Deg(c.neck_tilt_limit_rad - head_tilt + c.eye_limit_rad) << " deg (neck and eyes together)";
      throw GazeRequestError(Code::kUnreachable, message.str(), "direction");
    }
  }
}

void GazeStage::StartLook(const LookTarget& target, Issued issued) {
  worker_->Run([this, target, issued = std::move(issued)] { Issue(target, issued); });
}

void GazeStage::Issue(const LookTarget& target, const Issued& issued) {
  using Code = GazeRequestError::Code;
  const bool seen_a_frame = loop_->has_frame();  // none since the start or the last reset
  if (const auto* uv = std::get_if<Eigen::Vector2d>(&target)) {
    if (!seen_a_frame) return issued(GazeRequestError(Code::kNotReady, "no frame seen yet (since the start or the last sim reset): a pixel has nothing to refer to"), {});
    loop_->set_follow_attention(false);
    loop_->LookAtPixel(*uv);
  } else if (const auto* d = std::get_if<tracking::GazeDirection>(&target)) {
    loop_->set_follow_attention(false);
    loop_->LookAtDirection(*d);
  } else if (const auto* id = std::get_if<std::string>(&target)) {
    std::optional<tracking::EgomapEntry> entry;
    try {
      entry = egomap_->Find(*id);
    } catch (const tracking::EgomapError& error) {
      return issued(GazeRequestError(Code::kNotReady, std::string("the egomap cannot be read: ") + error.what()), {});
    }
    if (!entry) return issued(GazeRequestError(Code::kUnknownTarget, UnknownEntryMessage(*id, egomap_->entries()), "egomap_target"), {});
    loop_->set_follow_attention(false);
    loop_->Refixate(*entry);
  } else {
    if (!seen_a_frame) return issued(GazeRequestError(Code::kNotReady, "no frame seen yet (since the start or the last sim reset): nothing to look for a face in"), {});
    loop_->set_follow_attention(false);
    loop_->LookAtPerson();
  }
  restart_motion_ = true;
  LookProgress at = Progress();
  at.moving = false;
  issued(std::nullopt, at);
}

tracking::GazeDirection GazeStage::DirectionFromEye(const Eigen::Vector3d& p_Torso) const {
  const Eigen::Vector3d eye = tracking::X_TorsoEye(loop_options_.controller.geometry, Now().q, tracking::Side::kLeft).translation();
  return tracking::DirectionOf(p_Torso - eye);
}

std::string GazeStage::FileSighting(const std::string& target, const Eigen::Vector2d& uv,
                                    const tracking::ColourHistogram& histogram) {
  const GazeSnapshot now = Snapshot();
  const Eigen::Isometry3d X_TorsoEye = tracking::X_TorsoEye(loop_options_.controller.geometry, now.q, tracking::Side::kLeft);
  const double distance_m = (now.fixation_Torso - X_TorsoEye.translation()).norm();
  const tracking::GazeDirection ray = tracking::PixelToDirection(loop_options_.controller.camera, X_TorsoEye, uv);
  return egomap_->Record(target, X_TorsoEye.translation() + distance_m * tracking::UnitVector(ray), now.time_s, histogram);
}

LookProgress GazeStage::Progress() const {
  return {ticks_.load(), motions_done_.load(), searches_done_.load(), moving_now_.load() || restart_motion_.load()};
}

void GazeStage::HoldAttention() {
  attention_held_ = true;
  resume_attention_ = false;
  attention_resumes_s_ = std::numeric_limits<double>::infinity();
  worker_->Run([this] { loop_->set_follow_attention(false); });
}

void GazeStage::ResumeAttentionAfter(double after_s) {
  attention_resumes_s_ = Now().time_s + after_s;
  attention_held_ = false;
}

void GazeStage::ReleaseRequest() {
  worker_->Run([this] { loop_->ReleaseRequest(); });
}

void GazeStage::SetParams(std::optional<double> eye_s, std::optional<double> neck_s, std::optional<double> vor_gain) {
  double eye = 0, neck = 0;
  {
    const std::lock_guard lock(seen_mutex_);
    eye = eye_s.value_or(eye_s_);
    neck = neck_s.value_or(neck_s_);
  }
  // Checked here, on a copy, so that a bad value is the caller's error; applied on the worker.
  tracking::GazeController check(loop_options_.controller, Now());
  if (eye_s || neck_s) check.SetTrajectoryTimes(eye, neck);
  if (vor_gain) check.SetVorGain(*vor_gain);
  std::promise<void> done;
  worker_->Run([&] {
    if (eye_s || neck_s) loop_->controller().SetTrajectoryTimes(eye, neck);
    if (vor_gain) loop_->controller().SetVorGain(*vor_gain);
    done.set_value();
  });
  done.get_future().wait();
  const std::lock_guard lock(seen_mutex_);
  eye_s_ = eye;
  neck_s_ = neck;
  if (vor_gain) vor_gain_ = *vor_gain;
}

}  // namespace gazed
