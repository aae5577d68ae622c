#pragma once

#include <optional>

#include "common/units.h"
#include "service/stages/gaze_stage.h"

namespace gazed {

/// The target a LookAtRequest or a PokeRequest names by its `target` oneof: a pixel, a
/// direction or an egomap entry; nullopt for none of these (LookAt's person is its own).
template <typename Request>
std::optional<LookTarget> LookTargetOf(const Request& request) {
  switch (request.target_case()) {
    case Request::kPixel: return Eigen::Vector2d(request.pixel().u(), request.pixel().v());
    case Request::kDirection:
      return tracking::GazeDirection{Rad(request.direction().azimuth_deg()), Rad(request.direction().elevation_deg())};
    case Request::kEgomapTarget: return request.egomap_target();
    default: return std::nullopt;
  }
}

}  // namespace gazed
