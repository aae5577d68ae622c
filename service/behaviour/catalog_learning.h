#pragma once

#include <mutex>
#include <string>

#include "recognition/orientation_catalog.h"
#include "service/behaviour/poke_record.h"
#include "service/behaviour/poke_store.h"

namespace gazed {

/// The orientation catalog (thesis 4.3) learned as pokes finish: each poke with a mask
/// teaches it the appearance of the object's boundary on the contact frame, and the
/// steerable filter's reading of that frame teaches a second one (LearnSteered) for what
/// the boundaries have not shown yet. Both are kept in the poke store, so they survive
/// restarts. Thread-safe.
class CatalogLearning {
 public:
  /// The names the catalogs are kept under in the store.
  static constexpr const char* kName = "orientation_catalog";
  static constexpr const char* kSteeredName = "steered_orientation_catalog";

  /// Loads the catalogs kept in `store` (which must outlive this). One that does not load
  /// (corrupt, or of another format) is logged with the reason and a new catalog is
  /// started; it replaces the bad one at the next poke with a mask.
  /// @throws PokeStoreError if the store cannot be read.
  explicit CatalogLearning(PokeStore& store);

  /// Teaches the catalogs `record`'s boundary and contact frame if it has a mask, and
  /// stores them; a failure to store is logged (the catalogs in memory keep the samples).
  void Learn(const PokeRecord& record);

  /// "N boundary samples, X% of the 65536 appearances seen, Y% more one bit from one".
  std::string Summary() const;
  int64_t samples() const;
  /// A copy of the catalog as it is now.
  recognition::OrientationCatalog catalog() const;
  /// A copy of the steerable filter's catalog as it is now.
  recognition::OrientationCatalog steered() const;

 private:
  void Load(const char* name, recognition::OrientationCatalog& catalog);

  PokeStore& store_;
  mutable std::mutex mutex_;
  recognition::OrientationCatalog catalog_;
  recognition::OrientationCatalog steered_;
  std::string summary_;
};

}  // namespace gazed
