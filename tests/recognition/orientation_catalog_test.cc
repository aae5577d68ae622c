#include "recognition/orientation_catalog.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "recognition/orientation_map.h"

namespace gazed::recognition {
namespace {

constexpr PatchCode kRightHalf = 0b1100'1100'1100'1100;  // a vertical edge
constexpr double kPi = std::numbers::pi;

// A tilted edge: its turns, mirror images and inverse are all other appearances.
constexpr PatchCode kTilted = 0b1110'1110'1100'1000;

TEST(OrientationCatalogTest, ASampleTeachesItsAppearanceAndAllItsSymmetricVariants) {
  OrientationCatalog catalog;
  catalog.Add(kTilted, 1.0);
  catalog.Add(kTilted, 1.2);
  EXPECT_EQ(catalog.samples(), 2);
  const std::vector<OrientationEntry> table = catalog.Table();
  EXPECT_NEAR(table[kTilted].angle_rad, 1.1, 1e-4);
  EXPECT_NEAR(table[Inverted(kTilted)].angle_rad, 1.1, 1e-4) << "polarity does not matter";
  EXPECT_NEAR(OrientationDifference(table[Rotated(kTilted)].angle_rad, 1.1 + kPi / 2), 0, 1e-4) << "a quarter turn";
  EXPECT_NEAR(OrientationDifference(table[Mirrored(kTilted)].angle_rad, kPi - 1.1), 0, 1e-4);
  EXPECT_GT(table[kTilted].confidence, 0.5);
}

TEST(OrientationCatalogTest, AWindowThatCannotTellATiltAveragesItAway) {
  OrientationCatalog catalog;  // the right half bright is its own mirror image, inverted
  catalog.Add(kRightHalf, kPi / 2 + 0.1);
  EXPECT_NEAR(catalog.Table()[kRightHalf].angle_rad, kPi / 2, 1e-4);
}

TEST(OrientationCatalogTest, AnglesAreAveragedAsDoubleAnglesSoNearlyFlatOnesAgree) {
  OrientationCatalog catalog;
  const PatchCode bottom = Rotated(kRightHalf);  // a horizontal edge
  catalog.Add(bottom, 0.1);
  catalog.Add(bottom, kPi - 0.1);  // the same orientation, the other way round
  const OrientationEntry entry = catalog.Table()[bottom];
  EXPECT_LT(OrientationDifference(entry.angle_rad, 0), 1e-4) << entry.angle_rad;
  OrientationCatalog torn;  // at right angles: no orientation to speak of
  torn.Add(bottom, 0);
  torn.Add(bottom, kPi / 2);
  EXPECT_LT(torn.Table()[bottom].confidence, 0.05);
}

TEST(OrientationCatalogTest, AnUnseenAppearanceIsInterpolatedFromItsHammingNeighbours) {
  OrientationCatalog catalog;
  catalog.Add(kRightHalf, kPi / 2);
  const PatchCode one_off = kRightHalf ^ 1u;  // a speck of noise in a corner
  ASSERT_EQ(catalog.count(one_off), 0u);
  const std::vector<OrientationEntry> table = catalog.Table();
  EXPECT_NEAR(table[one_off].angle_rad, kPi / 2, 1e-4);
  EXPECT_NEAR(table[one_off].confidence, table[kRightHalf].confidence / 2, 1e-4);
  EXPECT_EQ(table[kRightHalf ^ 3u].confidence, 0) << "two bits away: nothing to go on";
  const CatalogCoverage coverage = catalog.Coverage();
  EXPECT_EQ(coverage.seen, 4) << "right, left, top and bottom halves";
  EXPECT_EQ(coverage.within_one, 4 * 16);
  EXPECT_THROW(catalog.Add(kRightHalf, std::nan("")), std::invalid_argument);
}

TEST(OrientationCatalogTest, ItRoundTripsThroughBytesAndACorruptBlobIsRefusedByName) {
  OrientationCatalog catalog;
  catalog.Add(0x1234, 0.3);
  catalog.Add(0x0FF0, 1.2);
  const std::string bytes = catalog.Serialise();
  const OrientationCatalog back = OrientationCatalog::Deserialise(bytes);
  EXPECT_EQ(back.samples(), 2);
  EXPECT_EQ(back.count(0x1234), catalog.count(0x1234));
  EXPECT_EQ(back.Table()[0x1234].angle_rad, catalog.Table()[0x1234].angle_rad);
  const auto refused = [](const std::string& blob) {
    try {
      OrientationCatalog::Deserialise(blob);
    } catch (const std::runtime_error& error) {
      return std::string(error.what());
    }
    return std::string("taken");
  };
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x40;
  EXPECT_NE(refused(flipped).find("checksum"), std::string::npos) << refused(flipped);
  EXPECT_NE(refused(bytes.substr(0, bytes.size() - 100)).find("truncated"), std::string::npos);
  EXPECT_NE(refused("hello").find("not an orientation catalog"), std::string::npos);
}

}  // namespace
}  // namespace gazed::recognition
