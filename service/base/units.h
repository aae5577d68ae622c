#pragma once

#include <numbers>

namespace gazed {

/// Angles: radians inside, degrees where people read and write them (the API, config keys,
/// logs). The one place the service and its clients convert.
constexpr double Deg(double rad) { return rad * 180 / std::numbers::pi; }
constexpr double Rad(double deg) { return deg * std::numbers::pi / 180; }

}  // namespace gazed
