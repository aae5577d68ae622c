#include "tracking/stereo_point.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "common/option_checks.h"

namespace gazed::tracking {
namespace {

std::nullopt_t Refuse(std::string* why, const std::string& reason) {
  if (why != nullptr) *why = reason;
  return std::nullopt;
}

}  // namespace

bool StereoPointOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.InRange("half_px", half_px, 3, 40);
  check.InRange("grow_steps", grow_steps, 1, 5);
  check.InRange("across_px", across_px, 0, 20);
  check.Require(near_m > 0 && far_m > near_m, "near_m, far_m", near_m, "0 < near_m < far_m");
  check.Require(min_correlation > 0 && min_correlation <= 1, "min_correlation", min_correlation, "in (0, 1]");
  check.AtLeast("min_contrast", min_contrast, 0.0);
  check.Require(min_uniqueness >= 0 && min_uniqueness <= 1, "min_uniqueness", min_uniqueness, "in [0, 1]");
  return check.Done(error);
}

std::optional<StereoPoint> StereoPointAt(const Pinhole& camera, const HeadGeometry& geometry, const JointAngles& q,
                                         const cv::Mat& left_rgb, const cv::Mat& right_rgb, const Eigen::Vector2d& uv,
                                         const StereoPointOptions& options, std::string* why) {
  if (std::string error; !options.IsValid(&error)) throw std::invalid_argument("StereoPointOptions: " + error);
  // A plain object's face has no texture of its own: the patch grows until it takes in
  // the object's edges, up to grow_steps times its size.
  const cv::Rect image({}, left_rgb.size());
  int h = options.half_px;
  cv::Rect patch;
  for (int grow = 1;; ++grow) {
    h = options.half_px * grow;
    patch = cv::Rect(static_cast<int>(std::lround(uv.x())) - h, static_cast<int>(std::lround(uv.y())) - h, 2 * h + 1,
                     2 * h + 1);
    if ((patch & image) != patch) return Refuse(why, "the point is too near the edge of the view to match");
    cv::Mat grey;
    cv::cvtColor(left_rgb(patch), grey, cv::COLOR_RGB2GRAY);
    cv::Scalar mean, deviation;
    cv::meanStdDev(grey, mean, deviation);
    if (deviation[0] >= options.min_contrast) break;
    if (grow == options.grow_steps) return Refuse(why, "the patch there is featureless: nothing to match");
  }

  const Eigen::Isometry3d X_L = X_TorsoEye(geometry, q, Side::kLeft), X_R = X_TorsoEye(geometry, q, Side::kRight);
  const Eigen::Vector3d ray = X_L.linear() * camera.Ray(uv);
  const auto near_uv = PointToPixel(camera, X_R, X_L.translation() + options.near_m * ray);
  const auto far_uv = PointToPixel(camera, X_R, X_L.translation() + options.far_m * ray);
  if (!near_uv || !far_uv) return Refuse(why, "the right eye cannot see along that ray");
  // The band the match may lie in: the epipolar segment, widened by the patch and across_px.
  const int margin = h + options.across_px;
  const cv::Rect band(cv::Point(static_cast<int>(std::floor(std::min(near_uv->x(), far_uv->x()))) - margin,
                                static_cast<int>(std::floor(std::min(near_uv->y(), far_uv->y()))) - margin),
                      cv::Point(static_cast<int>(std::ceil(std::max(near_uv->x(), far_uv->x()))) + margin + 1,
                                static_cast<int>(std::ceil(std::max(near_uv->y(), far_uv->y()))) + margin + 1));
  const cv::Rect window = band & cv::Rect({}, right_rgb.size());
  if (window.width <= 2 * h || window.height <= 2 * h) return Refuse(why, "the right eye does not see that point");
  cv::Mat scores;
  cv::matchTemplate(right_rgb(window), left_rgb(patch), scores, cv::TM_CCOEFF_NORMED);
  // Only positions near the epipolar line count: the band's box is wider for a slanted line.
  const Eigen::Vector2d a = *near_uv, d = (*far_uv - *near_uv).normalized();
  struct Candidate {
    float score;
    cv::Point at;
    double along;  // px along the epipolar line from the near end
  };
  std::vector<Candidate> candidates;
  for (int y = 0; y < scores.rows; ++y) {
    for (int x = 0; x < scores.cols; ++x) {
      const Eigen::Vector2d off = Eigen::Vector2d(window.x + x + h, window.y + y + h) - a;
      if (std::abs(off.x() * d.y() - off.y() * d.x()) > options.across_px + 0.5) continue;
      candidates.push_back({scores.at<float>(y, x), cv::Point(x, y), off.dot(d)});
    }
  }
  const auto best = std::max_element(candidates.begin(), candidates.end(),
                                     [](const Candidate& l, const Candidate& r) { return l.score < r.score; });
  if (best == candidates.end() || best->score < options.min_correlation) {
    const double score = best == candidates.end() ? -1 : best->score;
    return Refuse(why, "the right eye has no good match for it (best correlation " + std::to_string(score).substr(0, 4) + ")");
  }
  // A straight edge along the epipolar line, or a repeated texture, matches as well half a
  // patch away: its depth is anyone's guess.
  double rival = -1;
  for (const Candidate& c : candidates) {
    if (std::abs(c.along - best->along) > h) rival = std::max(rival, static_cast<double>(c.score));
  }
  if (best->score - rival < options.min_uniqueness) {
    return Refuse(why, "the right eye matches it as well in two places (correlation " + std::to_string(best->score).substr(0, 4) +
                           " and " + std::to_string(rival).substr(0, 4) + "): an edge along the line of sight, or a repeated texture");
  }
  const cv::Point at = best->at;
  const double correlation = best->score;
  const Eigen::Vector2d right_uv(window.x + at.x + h, window.y + at.y + h);
  const std::optional<Eigen::Vector3d> p = Triangulate(camera, X_L, uv, X_R, right_uv);
  if (!p) return Refuse(why, "the two eyes' rays do not meet in front of them");
  const double distance = (*p - X_L.translation()).norm();
  if (distance < options.near_m || distance > options.far_m) return Refuse(why, "the match lies off the near-far range");
  return StereoPoint{*p, right_uv, correlation, uv};
}

bool StereoNearOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.InRange("ring_px", ring_px, 2, 100);
  check.InRange("reach_px", reach_px, ring_px, 400);
  check.InRange("directions", directions, 4, 64);
  check.Require(min_same_colour >= 0 && min_same_colour <= 1, "min_same_colour", min_same_colour, "in [0, 1]");
  check.Require(colour_distance > 0, "colour_distance", colour_distance, "> 0");
  return check.Done(error);
}

std::optional<StereoPoint> StereoPointNear(const Pinhole& camera, const HeadGeometry& geometry, const JointAngles& q,
                                           const cv::Mat& left_rgb, const cv::Mat& right_rgb, const Eigen::Vector2d& uv,
                                           const StereoPointOptions& options, const StereoNearOptions& near,
                                           std::string* why) {
  if (std::string error; !near.IsValid(&error)) throw std::invalid_argument("StereoNearOptions: " + error);
  std::string here;
  if (auto point = StereoPointAt(camera, geometry, q, left_rgb, right_rgb, uv, options, &here)) return point;
  const cv::Rect image({}, left_rgb.size());
  const cv::Point centre(static_cast<int>(std::lround(uv.x())), static_cast<int>(std::lround(uv.y())));
  if (!image.contains(centre)) return Refuse(why, here);
  const cv::Vec3b colour = left_rgb.at<cv::Vec3b>(centre);
  const auto same_colour_share = [&](const cv::Point& at) {
    const cv::Rect patch = cv::Rect(at.x - options.half_px, at.y - options.half_px, 2 * options.half_px + 1,
                                    2 * options.half_px + 1) & image;
    int same = 0;
    for (int y = patch.y; y < patch.br().y; ++y) {
      for (int x = patch.x; x < patch.br().x; ++x) same += cv::norm(left_rgb.at<cv::Vec3b>(y, x), colour) <= near.colour_distance;
    }
    return patch.area() > 0 ? static_cast<double>(same) / patch.area() : 0.0;
  };
  StereoPointOptions edge = options;
  edge.grow_steps = 1;  // a point on an edge has its contrast in the plain patch
  const Eigen::Isometry3d X_L = X_TorsoEye(geometry, q, Side::kLeft);
  for (int r = near.ring_px; r <= near.reach_px; r += near.ring_px) {
    std::vector<StereoPoint> ring;
    std::vector<double> depths;
    for (int k = 0; k < near.directions; ++k) {
      const double a = 2 * M_PI * k / near.directions;
      const cv::Point at(centre.x + static_cast<int>(std::lround(r * std::cos(a))),
                         centre.y + static_cast<int>(std::lround(r * std::sin(a))));
      if (!image.contains(at) || same_colour_share(at) < near.min_same_colour) continue;
      if (auto point = StereoPointAt(camera, geometry, q, left_rgb, right_rgb, Eigen::Vector2d(at.x, at.y), edge)) {
        depths.push_back((X_L.inverse() * point->p_Torso).z());
        ring.push_back(*point);
      }
    }
    if (ring.empty()) continue;
    std::vector<double> sorted = depths;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2), sorted.end());
    const double depth = sorted[sorted.size() / 2];
    const size_t median = static_cast<size_t>(std::find(depths.begin(), depths.end(), depth) - depths.begin());
    StereoPoint point = ring[median];
    const Eigen::Vector3d ray = camera.Ray(uv);
    point.p_Torso = X_L * (ray * (depth / ray.z()));
    return point;
  }
  return Refuse(why, here + "; nor is there a point to match within " + std::to_string(near.reach_px) +
                         " px on the edge of what is there");
}

}  // namespace gazed::tracking
