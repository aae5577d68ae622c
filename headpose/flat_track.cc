#include "headpose/flat_track.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include "common/option_checks.h"
#include "common/units.h"

namespace gazed::headpose {
namespace {

constexpr int kPatchW = 64;  // upright face patch the eyes are searched in
constexpr int kPatchH = 80;
constexpr int kPatchMargin = 12;  // context round the patch for the cascade, patch px each side
constexpr double kMaxBoxOffCentre = 0.25;  // of the patch width
constexpr double kGoodFit = 0.08;  // outline fit error good enough to trust its colours
constexpr double kOutlineBlend = 0.5;  // weight of the probed outline against the mesh's prediction
constexpr double kMaxDeviation = 0.3;
constexpr int kMinNodes = 5;
constexpr int kMinLandmarks = 6;
constexpr int kDetectionRefinements = 3;
constexpr double kMaxOutlineChange = 0.04;
constexpr double kTiltPull = 0.2;  // of the surface frame's drift from the outline's tilt, per frame
constexpr double kRoundAspect = 0.25;  // height / width - 1 below which the tilt counts for less
// |log| of the outline's size against the size the cascade's face box implies, beyond
// which the outline is put back round the face.
constexpr double kMaxOutlineMisfit = 0.3;
// Surface coordinates further than this (head half-widths) from the front point mean the
// surface frame has gone wrong: no head turns that far and stays tracked.
constexpr double kMaxSurfaceRange = 1.1;

cv::RotatedRect Moved(const cv::RotatedRect& e, const Similarity& m) {
  cv::RotatedRect out = e;
  out.center = cv::Point2f(m.Apply(e.center));
  out.size = cv::Size2f(static_cast<float>(e.size.width * m.scale), static_cast<float>(e.size.height * m.scale));
  out.angle = static_cast<float>(e.angle + Deg(m.theta));
  return out;
}

// How far the probed outline's tilt is to be believed: a near-round fit (a face whose chin
// or hair the skin colour misses) has no axis to speak of, and the mesh's rotation knows better.
double AngleWeight(const cv::RotatedRect& probed) {
  return std::clamp((probed.size.height / probed.size.width - 1.0) / kRoundAspect, 0.0, 1.0);
}

// Moves the mesh's prediction `a` towards the probed outline `b` by `w`, at most
// kMaxOutlineChange of its size per frame: the outline may not run off onto a skin-coloured
// background faster than the mesh says the head grows.
cv::RotatedRect Blend(const cv::RotatedRect& a, const cv::RotatedRect& b, double w) {
  const auto mix = [w](double x, double y) { return (1 - w) * x + w * y; };
  const auto limited = [](double from, double to, double range) {
    return static_cast<float>(std::clamp(to, from - range, from + range));
  };
  const double step = kMaxOutlineChange * a.size.width;
  return cv::RotatedRect(cv::Point2f(limited(a.center.x, mix(a.center.x, b.center.x), step),
                                     limited(a.center.y, mix(a.center.y, b.center.y), step)),
                         cv::Size2f(limited(a.size.width, mix(a.size.width, b.size.width), step),
                                    limited(a.size.height, mix(a.size.height, b.size.height), step)),
                         static_cast<float>(a.angle + AngleWeight(b) * w * (b.angle - a.angle)));
}

// Maps face-patch pixels to the image: the outline becomes the patch's inscribed ellipse.
cv::Mat PatchToImage(const cv::RotatedRect& e) {
  const double a = Rad(e.angle), sx = e.size.width / kPatchW, sy = e.size.height / kPatchH;
  const double c = std::cos(a), s = std::sin(a);
  return (cv::Mat_<double>(2, 3) << c * sx, -s * sy, e.center.x - c * sx * kPatchW / 2 + s * sy * kPatchH / 2,
          s * sx, c * sy, e.center.y - s * sx * kPatchW / 2 - c * sy * kPatchH / 2);
}

cv::Point2f Map(const cv::Mat& a, const cv::Point2f& p) {
  return {static_cast<float>(a.at<double>(0, 0) * p.x + a.at<double>(0, 1) * p.y + a.at<double>(0, 2)),
          static_cast<float>(a.at<double>(1, 0) * p.x + a.at<double>(1, 1) * p.y + a.at<double>(1, 2))};
}

// `r`'s corners mapped by `a`, clockwise from the top left.
const FlatTrackOptions& Checked(const FlatTrackOptions& options) {
  if (std::string error; !options.IsValid(&error)) throw std::invalid_argument("flat-track options: " + error);
  return options;
}

std::vector<cv::Point2f> MappedCorners(const cv::Mat& a, const cv::Rect& r) {
  std::vector<cv::Point2f> corners;
  for (const cv::Point c : {r.tl(), cv::Point(r.x + r.width, r.y), r.br(), cv::Point(r.x, r.y + r.height)})
    corners.push_back(Map(a, cv::Point2f(c)));
  return corners;
}

}  // namespace

bool FlatTrackOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.Positive("focal_px", focal_px);
  check.Nested("head", head);
  check.Require(skin_inner_fraction > 0 && skin_inner_fraction <= 1, "skin_inner_fraction", skin_inner_fraction,
                "in (0, 1]");
  check.InRange("darkness_weight", darkness_weight, 0.0, 1.0);
  check.AtLeast("lost_after_frames", lost_after_frames, 0);
  check.Positive("drift_frames", drift_frames);
  check.InRange("max_reinit_change_deg", max_reinit_change_deg, 0, 180);
  check.Positive("persistent_frontal_frames", persistent_frontal_frames);
  check.AtLeast("frontal_weight_frames", frontal_weight_frames, 0);
  check.AtLeast("hold_frames", hold_frames, 0);
  check.Nested("two_layer", two_layer);
  check.Nested("outline", outline);
  check.Nested("mesh", mesh);
  check.Nested("region", region);
  check.Nested("eyes", eyes);
  check.Nested("frontal", frontal);
  return check.Done(error);  // reinitialise: either way
}

FlatTrack::FlatTrack(const FlatTrackOptions& options)
    : options_(Checked(options)),
      two_layer_(options.two_layer),
      mesh_(options.mesh),
      region_(options.region),
      frontal_(options.frontal),
      head_model_(options.head),
      hold_(options.hold_frames) {}

void FlatTrack::Reset() {
  two_layer_.Reset();
  prev_gray_.release();
  Lose();
  skin_.Reset();
}

void FlatTrack::Lose() {
  head_ = false;
  oriented_ = false;
  initialised_ = false;
  hold_.Reset();
  unoriented_run_ = 0;
  missed_ = 0;
  mesh_.Clear();
  state_ = FlatTrackState{};
}

void FlatTrack::FollowCamera(const cv::Mat& gray, const CameraMotion& camera) {
  if (prev_gray_.empty() || IsStill(camera, gray.size())) return;
  prev_gray_ = WarpOnto(prev_gray_, gray, camera);
  if (!head_) return;
  // Over a head's width the turn's homography is a similarity: the outline and the surface
  // frame move by the one at the head's centre, the mesh point by point.
  const cv::Point2f c = state_.outline.center, moved = Moved(camera, c);
  const cv::Point2f across = Moved(camera, c + cv::Point2f(1, 0)) - moved;
  const double scale = std::hypot(across.x, across.y), turn = std::atan2(across.y, across.x);
  const Similarity local{scale, turn, cv::Point2d(moved) - Similarity{scale, turn, {0, 0}}.Apply(cv::Point2d(c))};
  state_.outline = Moved(state_.outline, local);
  for (MeshNode& n : mesh_.nodes()) n.p = Moved(camera, n.p);
  surface_to_image_ = local.After(surface_to_image_);
}

HeadPoseEstimate FlatTrack::Track(const cv::Mat& rgb, const CameraMotion& camera) {
  if (rgb.empty()) throw std::invalid_argument("FlatTrack::Track: empty image");
  if (rgb.type() != CV_8UC3)
    throw std::invalid_argument("FlatTrack::Track: expected a CV_8UC3 RGB image, got type " +
                                std::to_string(rgb.type()) + " with " + std::to_string(rgb.channels()) + " channels");
  if (!prev_gray_.empty() && prev_gray_.size() != rgb.size()) Reset();
  cv::Mat gray;
  cv::cvtColor(rgb, gray, cv::COLOR_RGB2GRAY);
  two_layer_.Update(gray, camera);
  FollowCamera(gray, camera);
  state_.estimate.reinitialised = false;
  if (head_ && unoriented_run_ > options_.hold_frames) {
    // A head that cannot be oriented for so long is likely not the head: search afresh.
    Lose();
  }
  if (!head_) {
    Detect(rgb, gray);
  } else {
    Follow(rgb, gray);
  }
  prev_gray_ = gray;
  state_.focal_px = options_.focal_px;
  state_.principal_point = {(rgb.cols - 1) / 2.0, (rgb.rows - 1) / 2.0};
  return state_.estimate;
}

void FlatTrack::Detect(const cv::Mat& rgb, const cv::Mat& gray) {
  HeadOutline found;
  if (two_layer_.has_body()) found = FindHeadOutline(two_layer_.body_mask(), options_.outline);
  // A head that has not moved (or only rolled in place) gives no body or part of one:
  // a frontal face box seeds the outline instead.
  const std::optional<cv::Rect> face =
      frontal_.FindFaceInImage(gray, static_cast<int>(2 * options_.outline.min_semi_axis_px));
  if (face) {
    const cv::RotatedRect seed = OutlineFromFaceBox(*face);
    const cv::Point2f centre(static_cast<float>(face->x + face->width / 2.0), static_cast<float>(face->y + face->height / 2.0));
    if (!found.valid || EllipseRadius(found.ellipse, centre) > 0.5 || found.ellipse.size.width < 0.8 * seed.size.width) {
      skin_.Initialise(rgb, seed, options_.skin_inner_fraction);
      found.valid = true;
      found.ellipse = seed;
      found.fit_error = kGoodFit;
      found.hits.clear();
    }
  }
  if (!found.valid) return;
  if (found.fit_error <= kGoodFit) skin_.Initialise(rgb, found.ellipse, options_.skin_inner_fraction);
  // A moving blob is often only part of the head: let the outline grow onto skin now.
  for (int i = 0; i < kDetectionRefinements; ++i) {
    const HeadOutline grown = RefineHeadOutline(OutlineMask(rgb, found.ellipse), found.ellipse, kMaxDeviation,
                                                options_.outline);
    if (!grown.valid) break;
    const float tilt = found.ellipse.angle;
    found = grown;
    found.ellipse.angle = static_cast<float>(tilt + AngleWeight(grown.ellipse) * (grown.ellipse.angle - tilt));
  }
  head_ = true;
  state_ = FlatTrackState{};
  state_.outline = found.ellipse;
  state_.probe_hits = found.hits;
  region_.Reset();
  mesh_.Clear();
  mesh_.Populate(gray, found.ellipse);
  state_.principal_point = {(rgb.cols - 1) / 2.0, (rgb.rows - 1) / 2.0};
  // Someone walking in often faces the camera: look for a frontal pose at once.
  LocateEyes(rgb, gray, face);
  if (state_.frontal.frontal && MayReinitialise()) Reinitialise(rgb);
  Estimate(found.fit_error);
}

cv::Mat FlatTrack::OutlineMask(const cv::Mat& rgb, const cv::RotatedRect& around) const {
  // The outline is probed on the body layer until the skin colour is known, then on skin
  // (against the surroundings' colours) alone: the body layer keeps background the head has
  // just uncovered (where neither layer predicts a flat area better, a pixel keeps its
  // layer) and holds the outline back.
  if (!skin_.initialised()) return two_layer_.body_mask().clone();
  cv::Mat mask = cv::Mat::zeros(rgb.size(), CV_8UC1);
  const cv::RotatedRect reach(around.center, around.size * 1.4f, around.angle);  // the probes' reach
  const cv::Rect roi = cv::Rect(reach.boundingRect()) & cv::Rect(0, 0, rgb.cols, rgb.rows);
  if (roi.area() == 0) return mask;
  cv::Mat skin;
  cv::threshold(skin_.AgainstSurroundings(rgb(roi)), skin, 128, 255, cv::THRESH_BINARY);
  cv::morphologyEx(skin, skin, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_ELLIPSE, {7, 7}));
  skin.copyTo(mask(roi));
  return mask;
}

void FlatTrack::Follow(const cv::Mat& rgb, const cv::Mat& gray) {
  const cv::RotatedRect before = state_.outline;
  const std::optional<Similarity> motion = mesh_.Track(prev_gray_, gray);
  const cv::Point body = two_layer_.body_motion();
  const Similarity m = motion.value_or(Similarity{1, 0, {static_cast<double>(body.x), static_cast<double>(body.y)}});
  const cv::RotatedRect predicted = Moved(before, m);
  const cv::Mat mask = OutlineMask(rgb, predicted);
  HeadOutline probed = RefineHeadOutline(mask, predicted, kMaxDeviation, options_.outline);
  if (!probed.valid && skin_.initialised() && two_layer_.has_body()) {
    // Skin alone gave no head (its colour has drifted, or the light changed): the body layer
    // is the better evidence now.
    probed = RefineHeadOutline(mask | two_layer_.body_mask(), predicted, kMaxDeviation, options_.outline);
  }
  state_.probe_hits = probed.hits;
  if (probed.valid) {
    state_.outline = Blend(predicted, probed.ellipse, kOutlineBlend);
    missed_ = 0;
    if (probed.fit_error <= kGoodFit) skin_.Initialise(rgb, probed.ellipse, options_.skin_inner_fraction);
  } else {
    state_.outline = predicted;
    ++missed_;
  }
  const cv::Rect frame(0, 0, rgb.cols, rgb.rows);
  if (missed_ > options_.lost_after_frames || !frame.contains(cv::Point(state_.outline.center)) ||
      state_.outline.size.width < 2 * options_.outline.min_semi_axis_px || state_.outline.size.height > rgb.rows) {
    Lose();
    return;
  }
  mesh_.Prune(state_.outline);
  std::vector<cv::Point2f> from, to;
  for (const auto& n : mesh_.nodes()) from.push_back(n.prev), to.push_back(n.p);
  region_.Update(from, to, before, state_.outline);
  mesh_.Populate(gray, state_.outline);
  if (static_cast<int>(mesh_.nodes().size()) < kMinNodes) {
    Lose();
    return;
  }
  if (oriented_) UpdateSurface(motion);
  LocateEyes(rgb, gray);
  if (state_.frontal.frontal && MayReinitialise()) Reinitialise(rgb);
  ++frames_since_reinit_;
  Estimate(probed.valid ? probed.fit_error : options_.outline.max_fit_error);
}

void FlatTrack::UpdateSurface(const std::optional<Similarity>& motion) {
  if (motion) surface_to_image_ = motion->After(surface_to_image_);
  // Surface points inside the parallel region are landmarks for the surface frame.
  std::vector<cv::Point2f> s, p;
  for (const auto& n : mesh_.nodes())
    if (n.has_surface && region_.Contains(state_.outline, n.p)) s.emplace_back(n.s), p.push_back(n.p);
  if (static_cast<int>(s.size()) >= kMinLandmarks) {
    const std::optional<Similarity> fit = FitSimilarity(s, p, 1.5);
    if (fit && std::abs(std::log(fit->scale / surface_to_image_.scale)) < 0.2) surface_to_image_ = *fit;
  }
  // The mesh's turn drifts and the outline's tilt does not: the surface frame's angle is
  // pulled slowly back to where it stood against the tilt at the last re-initialisation.
  const double drift = std::remainder(Rad(state_.outline.angle) + tilt_offset_ - surface_to_image_.theta, 2 * kPi);
  const double turn = kTiltPull * AngleWeight(state_.outline) * drift;
  const cv::Point2d c(state_.outline.center);
  const Similarity about_centre{1, turn, c - Similarity{1, turn, {0, 0}}.Apply(c)};
  surface_to_image_ = about_centre.After(surface_to_image_);
  // Points entering the region take their surface coordinate from the current frame.
  const Similarity image_to_surface = surface_to_image_.Inverse();
  for (auto& n : mesh_.nodes())
    if (!n.has_surface && n.age > 0 && region_.Contains(state_.outline, n.p)) {
      n.has_surface = true;
      n.s = image_to_surface.Apply(n.p);
    }
}

void FlatTrack::LocateEyes(const cv::Mat& rgb, const cv::Mat& gray, const std::optional<cv::Rect>& image_face) {
  const cv::Mat to_image = PatchToImage(state_.outline);
  cv::Mat face, face_rgb;
  cv::warpAffine(gray, face, to_image, {kPatchW, kPatchH}, cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                 cv::BORDER_REPLICATE);
  cv::Mat skin;
  if (skin_.initialised()) {
    cv::warpAffine(rgb, face_rgb, to_image, {kPatchW, kPatchH}, cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                   cv::BORDER_REPLICATE);
    skin = skin_.Likelihood(face_rgb);
  }
  cv::Mat mask = cv::Mat::zeros(kPatchH, kPatchW, CV_8UC1);
  cv::ellipse(mask, {{kPatchW / 2.f, kPatchH / 2.f}, {kPatchW * 0.9f, kPatchH * 0.9f}, 0}, cv::Scalar(255),
              cv::FILLED);
  const std::optional<cv::Rect> box = FaceBox(gray, to_image, image_face);
  EyePair eyes =
      FindEyes(EyePathCost(face, skin, options_.darkness_weight), mask, EyeBand(face.size(), box), options_.eyes).eyes;
  state_.frontal = frontal_.Detect(face, eyes, box);
  if (!state_.frontal.frontal && box) {
    // The paths found no eyes, or not a frontal pair of them: try where the box puts them.
    const EyePair boxed = EyesFromFaceBox(*box);
    const FrontalResult by_box = frontal_.Detect(face, boxed, box);
    if (by_box.frontal || !eyes.found) eyes = boxed, state_.frontal = by_box;
  }
  frontal_run_ = state_.frontal.frontal ? frontal_run_ + 1 : 0;
  state_.eyes = eyes;
  if (box) CorrectOutline(*box, to_image);
  state_.face_box = box ? MappedCorners(to_image, *box) : std::vector<cv::Point2f>{};
  if (eyes.found) {
    state_.eyes.left = Map(to_image, eyes.left);
    state_.eyes.right = Map(to_image, eyes.right);
  }
}

std::optional<cv::Rect> FlatTrack::FaceBox(const cv::Mat& gray, const cv::Mat& to_image,
                                            const std::optional<cv::Rect>& image_face) {
  cv::Mat to_wide = to_image.clone();
  to_wide.col(2) -= kPatchMargin * (to_image.col(0) + to_image.col(1));
  cv::Mat wide;
  cv::warpAffine(gray, wide, to_wide, {kPatchW + 2 * kPatchMargin, kPatchH + 2 * kPatchMargin},
                 cv::INTER_LINEAR | cv::WARP_INVERSE_MAP, cv::BORDER_REPLICATE);
  std::optional<cv::Rect> box = frontal_.FindFace(wide, kPatchMargin);
  if (!box && image_face) {
    cv::Mat to_patch;
    cv::invertAffineTransform(to_image, to_patch);
    box = cv::boundingRect(MappedCorners(to_patch, *image_face));
  }
  // A box off the outline's middle is clutter (or another face), not this head.
  if (box && std::hypot(box->x + box->width / 2.0 - kPatchW / 2.0, box->y + box->height / 2.0 - kPatchH / 2.0) >
                 kMaxBoxOffCentre * kPatchW)
    box.reset();
  return box;
}

void FlatTrack::CorrectOutline(const cv::Rect& box, const cv::Mat& to_image) {
  const double ratio = kOutlinePerBox * box.width / kPatchW;
  if (std::abs(std::log(ratio)) < kMaxOutlineMisfit) return;
  // The outline has run off the head (onto a skin-coloured background, or shrunk onto
  // part of the face): put it back round the face the cascade sees.
  const cv::Point2f centre = Map(to_image, cv::Point2f(static_cast<float>(box.x + box.width / 2.0), static_cast<float>(box.y + box.height / 2.0)));
  const float scale = state_.outline.size.width / kPatchW;
  const cv::RotatedRect seed = OutlineFromFaceBox(cv::Rect(0, 0, box.width, box.width));
  state_.outline = cv::RotatedRect(centre, seed.size * scale, state_.outline.angle);
}

bool FlatTrack::FarFromFrontal() const {
  const EulerDeg& e = state_.estimate.euler;
  return std::abs(e.yaw) > options_.max_reinit_change_deg || std::abs(e.pitch) > options_.max_reinit_change_deg;
}

bool FlatTrack::MayReinitialise() const {
  if (!initialised_) return true;
  if (!options_.reinitialise) return false;
  return !oriented_ || frontal_run_ >= options_.persistent_frontal_frames || !FarFromFrontal();
}

void FlatTrack::Reinitialise(const cv::Mat& rgb) {
  const cv::Point2f bridge = (state_.eyes.left + state_.eyes.right) * 0.5f;
  const cv::Point2f eye_line = state_.eyes.right - state_.eyes.left;
  const Similarity measured{state_.outline.size.width / 2.0, std::atan2(eye_line.y, eye_line.x), cv::Point2d(bridge)};
  const double measured_b = head_model_.a * state_.outline.size.height / state_.outline.size.width;
  // A frontal pose that persists far from the estimate means the tracker has drifted: start afresh.
  const double since = frames_since_reinit_, weight = options_.frontal_weight_frames;
  const double gain = !oriented_ || FarFromFrontal() || weight == 0 ? 1.0 : since / (since + weight);
  surface_to_image_ = surface_to_image_.Toward(measured, gain);
  head_model_.b += gain * (measured_b - head_model_.b);
  tilt_offset_ = std::remainder(surface_to_image_.theta - Rad(state_.outline.angle), 2 * kPi);
  region_.Reset();
  const Similarity image_to_surface = surface_to_image_.Inverse();
  for (auto& n : mesh_.nodes()) {
    n.has_surface = region_.Contains(state_.outline, n.p);
    n.s = image_to_surface.Apply(n.p);
  }
  skin_.Initialise(rgb, state_.outline, options_.skin_inner_fraction);
  oriented_ = true;
  initialised_ = true;
  frames_since_reinit_ = 0;
  state_.estimate.reinitialised = true;
}

void FlatTrack::Estimate(double fit_error) {
  HeadPoseEstimate& e = state_.estimate;
  const cv::RotatedRect& o = state_.outline;
  e.tracked = head_;
  e.oriented = oriented_;
  e.held = false;
  state_.mesh = mesh_.nodes();
  state_.region_centre = region_.Centre(o);
  state_.region_radius = region_.Radius(o);
  state_.surface_to_image = surface_to_image_;
  const double quality = std::clamp(1 - fit_error / options_.outline.max_fit_error, 0.0, 1.0);
  const cv::Point2d centre = oriented_ ? cv::Point2d(state_.region_centre) : cv::Point2d(o.center);
  const Eigen::Vector3d ray = Eigen::Vector3d((centre.x - state_.principal_point.x) / options_.focal_px,
                                              (centre.y - state_.principal_point.y) / options_.focal_px, 1)
                                  .normalized();
  if (!oriented_) {
    // Before a frontal pose only the outline's tilt is known.
    e.coords = {o.center.x, o.center.y, o.size.width / 2.0, Rad(o.angle), 0, 0};
    e.euler = {0, 0, o.angle};
    e.position = ray * (options_.focal_px / e.coords.z / ray.z());
    e.confidence = 0.2 * quality;
    ++unoriented_run_;
    if (const auto held = hold_.Unoriented()) {
      e.held = true;
      e.euler = held->first;
      e.confidence *= held->second;
    }
    return;
  }
  const cv::Point2d s = surface_to_image_.Inverse().Apply(centre);
  const FlatTrackView view{s + head_model_.bridge, surface_to_image_.theta};
  if (std::hypot(view.s.x, view.s.y) > kMaxSurfaceRange) {
    // Drift has carried the surface frame off the head: wait for the next frontal pose.
    oriented_ = false;
    Estimate(fit_error);
    return;
  }
  e.coords = {centre.x, centre.y, surface_to_image_.scale, surface_to_image_.theta, s.x, s.y};
  e.euler = EulerFromView(head_model_, view, ray);
  hold_.Oriented(e.euler);
  unoriented_run_ = 0;
  // The parallel region lies at depth f / z; the centre is behind it by the model.
  const Eigen::Vector3d surface = ray * (options_.focal_px / e.coords.z / ray.z());
  e.position = surface - RotationFromEuler(e.euler) * PointFromSurface(head_model_, view.s);
  int landmarks = 0;
  for (const auto& n : state_.mesh) landmarks += n.has_surface && region_.Contains(o, n.p);
  e.confidence = std::clamp(quality * std::min(1.0, landmarks / 8.0) * std::exp(-frames_since_reinit_ / options_.drift_frames),
                            0.0, 1.0);
}

}  // namespace gazed::headpose
