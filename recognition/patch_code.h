#pragma once

#include <cstddef>
#include <cstdint>

namespace gazed::recognition {

/// A 4x4 window's appearance (thesis 4.3): each pixel quantised to above or below the
/// window's mean luminance, bit 4 * row + col set where it is above. 65536 appearances.
using PatchCode = uint16_t;

constexpr int kPatchSide = 4;
constexpr int kAppearances = 1 << (kPatchSide * kPatchSide);

/// One window's appearance and how far its grey levels span.
struct Appearance {
  PatchCode code = 0;
  int contrast = 0;  ///< max - min grey level, [0, 255]
};

/// The 4x4 window whose top-left pixel is `top_left`, in a CV_8UC1 image whose rows are
/// `stride` bytes apart. A pixel equal to the mean counts as below it. Inline: the
/// orientation filter calls it for every pixel.
inline Appearance AppearanceOf(const uint8_t* top_left, size_t stride) {
  uint8_t p[kPatchSide * kPatchSide];
  int sum = 0, lo = 255, hi = 0;
  for (int r = 0; r < kPatchSide; ++r) {
    for (int c = 0; c < kPatchSide; ++c) {
      const uint8_t v = top_left[r * stride + c];
      p[r * kPatchSide + c] = v;
      sum += v;
      lo = v < lo ? v : lo;
      hi = v > hi ? v : hi;
    }
  }
  const int threshold = sum >> 4;  // 16 v > sum  <=>  v > floor(sum / 16), for integer v
  unsigned code = 0;
  for (int i = 0; i < kPatchSide * kPatchSide; ++i) code |= static_cast<unsigned>(p[i] > threshold) << i;
  return {static_cast<PatchCode>(code), hi - lo};
}

/// The window turned a quarter turn, +90 deg in image coordinates (x right, y down): an
/// edge at angle a (radians, from +x towards +y) becomes one at a + pi/2.
PatchCode Rotated(PatchCode code);
/// The window mirrored left to right: an edge at a becomes one at pi - a.
PatchCode Mirrored(PatchCode code);
/// Foreground and background swapped: the edge's angle is unchanged.
inline PatchCode Inverted(PatchCode code) { return static_cast<PatchCode>(~code); }

inline int HammingDistance(PatchCode a, PatchCode b) { return __builtin_popcount(static_cast<unsigned>(a ^ b)); }

}  // namespace gazed::recognition
