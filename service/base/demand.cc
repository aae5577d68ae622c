#include "service/base/demand.h"

#include <cstdio>
#include <cstdlib>

namespace gazed::internal {

void DemandFailed(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "gazed: internal error: GAZED_DEMAND(%s) failed at %s:%d\n", condition, file, line);
  std::abort();
}

}  // namespace gazed::internal
