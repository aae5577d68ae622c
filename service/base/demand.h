#pragma once

// Checks that hold in every build type (the default build defines NDEBUG, so assert()
// would vanish): GAZED_DEMAND for the service's own invariants, which abort (a bug: there
// is nothing the caller could do); GAZED_THROW_UNLESS for what a caller passed in, which
// throws std::invalid_argument naming the function, the condition and the values.

#include <sstream>
#include <stdexcept>
#include <string>

namespace gazed::internal {

[[noreturn]] void DemandFailed(const char* condition, const char* file, int line);

}  // namespace gazed::internal

/// Aborts with the condition, file and line if `condition` is false.
#define GAZED_DEMAND(condition) \
  ((condition) ? static_cast<void>(0) : ::gazed::internal::DemandFailed(#condition, __FILE__, __LINE__))

/// Throws std::invalid_argument("<function>: need <condition>; got <values>") if
/// `condition` is false; `values` is anything `ostream <<` takes: `"rate_hz " << rate_hz`.
#define GAZED_THROW_UNLESS(condition, values)                                           \
  do {                                                                                   \
    if (!(condition)) {                                                                  \
      std::ostringstream gazed_message_;                                                 \
      gazed_message_ << __func__ << ": need " << #condition << "; got " << values;       \
      throw std::invalid_argument(gazed_message_.str());                                 \
    }                                                                                    \
  } while (false)
