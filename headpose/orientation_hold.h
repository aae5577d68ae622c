#pragma once

#include <optional>
#include <utility>

#include "headpose/head_pose.h"

namespace gazed::headpose {

/// Keeps the last orientation flat-track measured, to report (at falling confidence)
/// while the surface frame is briefly lost: a better guess than facing the camera.
class OrientationHold {
 public:
  /// `frames`: how many unoriented frames the last orientation is still reported for.
  explicit OrientationHold(int frames) : frames_(frames) {}

  void Oriented(const EulerDeg& euler) {
    last_ = euler;
    unoriented_ = 0;
  }
  /// Called once per unoriented frame: the held orientation and the factor (in (0, 1))
  /// its confidence is scaled by, or nullopt once it is too old or there is none.
  std::optional<std::pair<EulerDeg, double>> Unoriented();
  void Reset() { last_.reset(); }

 private:
  int frames_;
  int unoriented_ = 0;
  std::optional<EulerDeg> last_;
};

}  // namespace gazed::headpose
