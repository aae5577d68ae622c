#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "recognition/patch_code.h"

namespace gazed::recognition {

/// One appearance's orientation, as the filter reads it.
struct OrientationEntry {
  float angle_rad = 0;   ///< the edge's direction, [0, pi), from +x towards +y (image axes)
  float confidence = 0;  ///< [0, 1]; 0 for an appearance neither seen nor next to a seen one
};

/// How much of the 65536 appearances the catalog has seen (thesis: 76% after about 500
/// boundaries, the rest all within Hamming distance one of a seen one).
struct CatalogCoverage {
  int seen = 0;        ///< appearances observed at least once, variants included
  int within_one = 0;  ///< unseen ones with a seen appearance one bit away
};

/// The empirical orientation catalog (thesis 4.3): 4x4 appearances sampled along poked
/// boundaries, each labelled with the boundary's angle. Every sample is entered with its
/// symmetric variants (quarter turns, mirror, inverted polarity) and angles are averaged
/// as double angles (Granlund), so a and a + pi are one orientation. Not thread-safe.
class OrientationCatalog {
 public:
  OrientationCatalog();

  /// Adds one sample: `code` seen on a boundary at `angle_rad` (any real; taken mod pi).
  /// @throws std::invalid_argument for a non-finite angle.
  void Add(PatchCode code, double angle_rad);

  /// Samples added, not counting their variants.
  int64_t samples() const { return samples_; }
  /// Observations of one appearance, variants of other samples included.
  uint32_t count(PatchCode code) const { return count_[code]; }
  CatalogCoverage Coverage() const;

  /// The look-up table, indexed by PatchCode: a seen appearance's mean angle, with the
  /// resultant length of its double angles times n / (n + 1) (one sample says little) for
  /// confidence; an unseen one's from its seen Hamming neighbours, at half that.
  std::vector<OrientationEntry> Table() const;

  /// The catalog as bytes, to persist: a header, the counts and double-angle sums, and a
  /// checksum.
  std::string Serialise() const;
  /// @throws std::runtime_error saying what is wrong with a truncated, foreign or corrupt blob.
  static OrientationCatalog Deserialise(const std::string& bytes);

 private:
  std::vector<uint32_t> count_;
  std::vector<double> cos2_, sin2_;  // sums of cos 2a and sin 2a per appearance
  int64_t samples_ = 0;
};

}  // namespace gazed::recognition
