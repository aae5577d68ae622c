#include "recognition/patch_code.h"

#include <gtest/gtest.h>

namespace gazed::recognition {
namespace {

// Bits 4 * row + col: the right half bright is a vertical edge.
constexpr PatchCode kRightHalf = 0b1100'1100'1100'1100;
constexpr PatchCode kBottomHalf = 0b1111'1111'0000'0000;

TEST(PatchCodeTest, AWindowIsQuantisedAboutItsMean) {
  const uint8_t window[4][4] = {{10, 10, 200, 200}, {10, 10, 200, 200}, {10, 12, 200, 199}, {10, 10, 200, 200}};
  const Appearance seen = AppearanceOf(&window[0][0], 4);
  EXPECT_EQ(seen.code, kRightHalf);
  EXPECT_EQ(seen.contrast, 190);
  const uint8_t flat[4][4] = {};
  EXPECT_EQ(AppearanceOf(&flat[0][0], 4).code, 0) << "equal to the mean is below it";
}

TEST(PatchCodeTest, TurnsMirrorsAndInversionAreTheWindowsSymmetries) {
  EXPECT_EQ(Rotated(kRightHalf), kBottomHalf) << "a quarter turn, y down: right goes to bottom";
  EXPECT_EQ(Mirrored(kRightHalf), Inverted(kRightHalf));
  EXPECT_EQ(Mirrored(kBottomHalf), kBottomHalf);
  for (const PatchCode code : {PatchCode{0x1234}, PatchCode{0xBEEF}, kRightHalf}) {
    EXPECT_EQ(Rotated(Rotated(Rotated(Rotated(code)))), code);
    EXPECT_EQ(Mirrored(Mirrored(code)), code);
    EXPECT_EQ(HammingDistance(code, Inverted(code)), 16);
  }
  // A single bit at (x, y) = (1, 0) turns to (3 - 0, 1).
  EXPECT_EQ(Rotated(1 << 1), 1 << (4 * 1 + 3));
}

}  // namespace
}  // namespace gazed::recognition
