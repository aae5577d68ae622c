#include "tracking/habituation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "common/option_checks.h"

namespace gazed::tracking {

bool HabituationOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.Require(radius_rad > 0 && radius_rad < M_PI / 2, "radius_rad", radius_rad, "in (0, pi/2)");
  check.Positive("build_time_s", build_time_s);
  check.Positive("decay_time_s", decay_time_s);
  return check.Done(error);
}

Habituation::Habituation(const Options& options) : options_(options) {
  if (std::string error; !options.IsValid(&error)) throw std::invalid_argument("habituation options: " + error);
}

void Habituation::Update(double dt_s, const GazeDirection& fixation) {
  const double decay = std::exp(-dt_s / options_.decay_time_s);
  Spot* here = nullptr;
  for (Spot& spot : spots_) {
    if (!here && AngleBetween(spot.direction, fixation) < options_.radius_rad) {
      here = &spot;
    } else {
      spot.level *= decay;
    }
  }
  if (here == nullptr) {
    spots_.push_back({fixation, 0});
    here = &spots_.back();
  }
  here->direction = fixation;
  here->level = std::min(1.0, here->level + dt_s / options_.build_time_s);
  std::erase_if(spots_, [](const Spot& spot) { return spot.level < 0.01; });
}

double Habituation::Level(const GazeDirection& direction) const {
  double level = 0;
  for (const Spot& spot : spots_) {
    const double a = AngleBetween(spot.direction, direction) / options_.radius_rad;
    level = std::max(level, spot.level * std::exp(-0.5 * a * a));
  }
  return level;
}

cv::Mat Habituation::Map(const Pinhole& camera, const Eigen::Isometry3d& X_TorsoEye) const {
  cv::Mat map = cv::Mat::zeros(camera.height, camera.width, CV_32F);
  const double sigma_px = camera.fx * std::tan(options_.radius_rad);
  for (const Spot& spot : spots_) {
    const std::optional<Eigen::Vector2d> centre = DirectionToPixel(camera, X_TorsoEye, spot.direction);
    if (!centre) continue;
    const int reach = static_cast<int>(3 * sigma_px);
    const int c0 = std::max(0, static_cast<int>(centre->x()) - reach), c1 = std::min(camera.width, static_cast<int>(centre->x()) + reach);
    const int r0 = std::max(0, static_cast<int>(centre->y()) - reach), r1 = std::min(camera.height, static_cast<int>(centre->y()) + reach);
    for (int r = r0; r < r1; ++r) {
      float* row = map.ptr<float>(r);
      for (int c = c0; c < c1; ++c) {
        const double du = (c - centre->x()) / sigma_px, dv = (r - centre->y()) / sigma_px;
        row[c] = std::max(row[c], static_cast<float>(spot.level * std::exp(-0.5 * (du * du + dv * dv))));
      }
    }
  }
  return map;
}

}  // namespace gazed::tracking
