#pragma once

#include <stdexcept>

namespace gazed {

/// The store cannot do what was asked (unwritable or corrupt file, full disk), saying
/// what to do about it.
class PokeStoreError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace gazed
