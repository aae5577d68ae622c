#include "tracking/minimum_jerk.h"

#include <algorithm>

namespace gazed::tracking {

double MinimumJerk(double t_s, double duration_s) {
  const double x = std::clamp(t_s / duration_s, 0.0, 1.0);
  return x * x * x * (10 + x * (-15 + 6 * x));
}

double MinimumJerkRate(double t_s, double duration_s) {
  const double x = std::clamp(t_s / duration_s, 0.0, 1.0);
  return 30 * x * x * (1 - x) * (1 - x) / duration_s;
}

}  // namespace gazed::tracking
