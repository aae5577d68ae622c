#include "recognition/orientation_map.h"

#include <cmath>
#include <numbers>

namespace gazed::recognition {

double OrientationDifference(double a, double b) {
  const double d = std::fmod(std::abs(a - b), std::numbers::pi);
  return std::min(d, std::numbers::pi - d);
}

}  // namespace gazed::recognition
