#include "headpose/orientation_hold.h"

#include <algorithm>

namespace gazed::headpose {

std::optional<std::pair<EulerDeg, double>> OrientationHold::Unoriented() {
  unoriented_ = std::min(unoriented_ + 1, frames_ + 1);
  if (!last_ || unoriented_ > frames_) return std::nullopt;
  return std::make_pair(*last_, 1 - static_cast<double>(unoriented_) / (frames_ + 1));
}

}  // namespace gazed::headpose
