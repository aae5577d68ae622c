#pragma once

namespace gazed {

/// Angles: radians inside, degrees where people read and write them (the API, config keys,
/// scene files, logs, the head-pose datasets). The one place anything converts.
/// (Not std::numbers: the files that include Simbody build as C++17.)
constexpr double kPi = 3.14159265358979323846;
constexpr double Deg(double rad) { return rad * 180 / kPi; }
constexpr double Rad(double deg) { return deg * kPi / 180; }

}  // namespace gazed
