#include "recognition/patch_code.h"

#include <utility>

namespace gazed::recognition {
namespace {

// Moves every set bit (x, y) to to(x, y).
template <typename To>
PatchCode Remapped(PatchCode code, To to) {
  PatchCode out = 0;
  for (int y = 0; y < kPatchSide; ++y) {
    for (int x = 0; x < kPatchSide; ++x) {
      if (!((code >> (kPatchSide * y + x)) & 1u)) continue;
      const auto [tx, ty] = to(x, y);
      out |= static_cast<PatchCode>(1u << (kPatchSide * ty + tx));
    }
  }
  return out;
}

}  // namespace

// About the window's centre (1.5, 1.5), (x, y) goes to (3 - y, x): a vector (dx, dy) to
// (-dy, dx), which is +90 deg with y pointing down.
PatchCode Rotated(PatchCode code) {
  return Remapped(code, [](int x, int y) { return std::pair(kPatchSide - 1 - y, x); });
}

PatchCode Mirrored(PatchCode code) {
  return Remapped(code, [](int x, int y) { return std::pair(kPatchSide - 1 - x, y); });
}

}  // namespace gazed::recognition
