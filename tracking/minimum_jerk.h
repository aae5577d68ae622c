#pragma once

namespace gazed::tracking {

/// Progress in [0, 1] of a minimum-jerk trajectory (Flash and Hogan; iCub's gaze
/// controller) `t_s` into a movement of `duration_s`: 10 x^3 - 15 x^4 + 6 x^5, x = t / T
/// clamped to [0, 1]. @pre duration_s > 0.
double MinimumJerk(double t_s, double duration_s);

/// d/dt of MinimumJerk, 1/s.
double MinimumJerkRate(double t_s, double duration_s);

}  // namespace gazed::tracking
