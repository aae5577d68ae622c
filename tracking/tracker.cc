#include "tracking/tracker.h"

#include <algorithm>
#include <cmath>

#include <stdexcept>

#include <opencv2/imgproc.hpp>

#include "common/option_checks.h"

namespace gazed::tracking {

const char* TrackerStateName(TrackerState state) {
  switch (state) {
    case TrackerState::kIdle: return "idle";
    case TrackerState::kTracking: return "tracking";
    case TrackerState::kSlipping: return "slipping";
    case TrackerState::kLost: return "lost";
  }
  return "?";
}

const char* TrackLossName(TrackLoss loss) {
  switch (loss) {
    case TrackLoss::kNone: return "none";
    case TrackLoss::kSlipped: return "slipped";
    case TrackLoss::kOutOfView: return "left the view";
    case TrackLoss::kFeatureless: return "featureless";
  }
  return "?";
}

bool TrackerOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.Require(template_px >= 3 && template_px % 2 == 1, "template_px", template_px, "odd and >= 3");
  check.Positive("search_radius_px", search_radius_px);
  check.InRange("slip_correlation", slip_correlation, -1.0, 1.0);
  check.Positive("frames_to_lose", frames_to_lose);
  check.InRange("template_update", template_update, 0.0, 1.0);
  check.AtLeast("min_contrast", min_contrast, 0);
  check.InRange("commit_near_px", commit_near_px, 0, 200);
  return check.Done(error);
}

Tracker::Tracker(const Options& options) : options_(options) {
  if (std::string error; !options.IsValid(&error)) throw std::invalid_argument("tracker options: " + error);
}

namespace {

// `pixel` clamped so a `side` template around it fits in `size`.
cv::Point2d Clamped(const cv::Point2d& pixel, int side, cv::Size size) {
  const int half = side / 2;
  return {std::clamp(pixel.x, static_cast<double>(half), static_cast<double>(size.width - 1 - half)),
          std::clamp(pixel.y, static_cast<double>(half), static_cast<double>(size.height - 1 - half))};
}

cv::Rect TemplateBox(const cv::Point2d& centre, int side) {
  return {static_cast<int>(std::lround(centre.x)) - side / 2, static_cast<int>(std::lround(centre.y)) - side / 2, side, side};
}

}  // namespace

bool Tracker::Textured(const cv::Mat& rgb, const cv::Point2d& pixel) const {
  cv::Mat grey;
  cv::cvtColor(rgb(TemplateBox(Clamped(pixel, options_.template_px, rgb.size()), options_.template_px)), grey, cv::COLOR_RGB2GRAY);
  cv::Scalar mean, deviation;
  cv::meanStdDev(grey, mean, deviation);
  return deviation[0] >= options_.min_contrast;
}

std::optional<cv::Point2d> Tracker::NearestTextured(const cv::Mat& rgb, const cv::Point2d& pixel) const {
  constexpr int kRingStepPx = 4, kDirections = 16;
  constexpr double kSameColour = 40;     // sum of RGB differences of a pixel of the target's colour
  constexpr double kColourShare = 0.2;  // of the patch's pixels, for it to be on the same object
  const cv::Point at(std::clamp(static_cast<int>(pixel.x), 0, rgb.cols - 1), std::clamp(static_cast<int>(pixel.y), 0, rgb.rows - 1));
  const cv::Vec3b colour = rgb.at<cv::Vec3b>(at);
  for (int r = kRingStepPx; r <= options_.commit_near_px; r += kRingStepPx) {
    for (int k = 0; k < kDirections; ++k) {
      const double a = 2 * M_PI * k / kDirections;
      const cv::Point2d p = Clamped(pixel + cv::Point2d(r * std::cos(a), r * std::sin(a)), options_.template_px, rgb.size());
      if (!Textured(rgb, p)) continue;
      const cv::Mat patch = rgb(TemplateBox(p, options_.template_px));
      int same = 0;
      for (auto it = patch.begin<cv::Vec3b>(); it != patch.end<cv::Vec3b>(); ++it) {
        same += std::abs((*it)[0] - colour[0]) + std::abs((*it)[1] - colour[1]) + std::abs((*it)[2] - colour[2]) < kSameColour;
      }
      if (same >= kColourShare * static_cast<double>(patch.total())) return p;
    }
  }
  return std::nullopt;
}

bool Tracker::Commit(const cv::Mat& rgb, const cv::Point2d& pixel, TargetSource source) {
  if (rgb.empty()) {  // no frame yet: nothing to take a template from
    state_ = TrackerState::kLost;
    loss_ = TrackLoss::kFeatureless;
    return false;
  }
  pixel_ = Clamped(pixel, options_.template_px, rgb.size());
  bool textured = Textured(rgb, pixel_);
  if (!textured && source == TargetSource::kEgomap && options_.commit_near_px > 0) {
    if (const std::optional<cv::Point2d> edge = NearestTextured(rgb, pixel)) {
      pixel_ = *edge;
      textured = true;
    }
  }
  rgb(TemplateBox(pixel_, options_.template_px)).copyTo(template_);
  source_ = source;
  slipping_frames_ = 0;
  state_ = textured ? TrackerState::kTracking : TrackerState::kLost;
  loss_ = textured ? TrackLoss::kNone : TrackLoss::kFeatureless;
  return textured;
}

cv::Point2d Tracker::Match(const cv::Mat& rgb, const cv::Mat& templ, cv::Rect window, double* correlation) {
  window &= cv::Rect(0, 0, rgb.cols, rgb.rows);
  if (window.width < templ.cols || window.height < templ.rows) {
    *correlation = -1;
    return {window.x + window.width / 2.0, window.y + window.height / 2.0};
  }
  cv::Mat scores;
  cv::matchTemplate(rgb(window), templ, scores, cv::TM_CCOEFF_NORMED);
  double best;
  cv::Point at;
  cv::minMaxLoc(scores, nullptr, &best, nullptr, &at);
  // Sub-pixel peak by a parabola through the neighbours in each direction.
  auto refine = [&](int i, int n, auto score) {
    if (i <= 0 || i >= n - 1) return 0.0;
    const double a = score(i - 1), b = score(i), c = score(i + 1);
    const double d = a - 2 * b + c;
    return d < 0 ? 0.5 * (a - c) / d : 0.0;
  };
  const double du = refine(at.x, scores.cols, [&](int x) { return scores.at<float>(at.y, x); });
  const double dv = refine(at.y, scores.rows, [&](int y) { return scores.at<float>(y, at.x); });
  *correlation = best;
  return {window.x + at.x + du + templ.cols / 2, window.y + at.y + dv + templ.rows / 2};
}

TrackResult Tracker::Update(const cv::Mat& rgb, const cv::Point2d& predicted_shift_px,
                            const cv::Point2d* attention_locus) {
  TrackResult result;
  const TrackerState before = state_;
  if (state_ == TrackerState::kLost && attention_locus != nullptr) {
    result.reacquired = Commit(rgb, *attention_locus, TargetSource::kAttention);
  } else if (state_ == TrackerState::kTracking || state_ == TrackerState::kSlipping) {
    Follow(rgb, pixel_ + predicted_shift_px, &result.correlation);
  }
  if (state_ == TrackerState::kLost && before != TrackerState::kLost) result.loss = loss_;
  result.state = state_;
  result.pixel = pixel_;
  result.source = source_;
  return result;
}

void Tracker::Follow(const cv::Mat& rgb, const cv::Point2d& predicted, double* correlation) {
  const int half = options_.template_px / 2;
  if (predicted.x < half || predicted.y < half || predicted.x > rgb.cols - 1 - half || predicted.y > rgb.rows - 1 - half) {
    // Matching in what is left of the window would lock onto the image's edge.
    state_ = TrackerState::kLost;
    loss_ = TrackLoss::kOutOfView;
    return;
  }
  const int reach = options_.search_radius_px + half;
  const cv::Rect window(static_cast<int>(predicted.x) - reach, static_cast<int>(predicted.y) - reach,
                        2 * reach + 1, 2 * reach + 1);
  const cv::Point2d found = Match(rgb, template_, window, correlation);
  if (*correlation >= options_.slip_correlation) {
    pixel_ = found;
    slipping_frames_ = 0;
    state_ = TrackerState::kTracking;
    const cv::Rect box(static_cast<int>(std::lround(found.x)) - half, static_cast<int>(std::lround(found.y)) - half,
                       options_.template_px, options_.template_px);
    if ((box & cv::Rect(0, 0, rgb.cols, rgb.rows)) == box) {
      cv::addWeighted(template_, 1 - options_.template_update, rgb(box), options_.template_update, 0, template_);
    }
  } else {
    pixel_ = predicted;  // coast on the prediction while slipping
    state_ = ++slipping_frames_ >= options_.frames_to_lose ? TrackerState::kLost : TrackerState::kSlipping;
    if (state_ == TrackerState::kLost) loss_ = TrackLoss::kSlipped;
  }
}

}  // namespace gazed::tracking
