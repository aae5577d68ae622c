#pragma once

#include <stdexcept>

namespace gazed {

/// A configuration mistake, with a message that names the key, the value and the fix.
/// Thrown by every layer that takes settings (camera, sim, DDS) and by the config parser.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace gazed
