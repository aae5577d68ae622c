#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "recognition/known_objects.h"
#include "recognition/view_clusters.h"
#include "service/behaviour/catalog_learning.h"
#include "service/behaviour/poke_record.h"
#include "service/behaviour/poke_store.h"

namespace gazed {

/// The object memory (thesis 5.8, 5.10) kept in the poke store: each poke that cut its
/// object out is enrolled as a view of an object, one recognised on the view or a new one,
/// and filed under that object's id, never given again. The views are the pokes, so their
/// images are stored once. Each change builds what is known afresh, every view entered
/// again through the orientation catalog as it now is (one filter for all views, which
/// keep their objects), and hands it on. After each enrolment every view is clustered
/// again offline (5.11's stabilised interface: recognition::ClusterViews, then StableIds),
/// so a view enrolment filed under a same-coloured object's id moves to its own, and an
/// id keeps what it meant: a group takes the id most of its views had. An id left with no
/// views is retired, never given again. Thread-safe.
class ObjectMemory {
 public:
  using OnKnown = std::function<void(std::shared_ptr<const recognition::KnownObjects>)>;
  /// An id gone: forgotten (`into` none), or retired by clustering, its views now mostly `into`'s.
  using OnRetired = std::function<void(int object, std::optional<int> into)>;

  /// Loads the objects kept in `store` and builds what is known from them, handed to
  /// `on_known` before this returns; `store` and `catalog` must outlive this. A view whose
  /// poke has no images any more is left out and logged. @throws PokeStoreError if the
  /// store cannot be read.
  ObjectMemory(PokeStore& store, const CatalogLearning& catalog, OnKnown on_known, OnRetired on_retired = {},
               const recognition::ViewClusterOptions& clusters = {});

  /// Enrols the view of `record` (a finished poke, stored) if it has a mask, after the
  /// catalog has learned from it, and clusters all views again; returns its object's id.
  /// An id the clustering retires is handed to `on_retired`. A view that cannot be stored
  /// is logged and gives nullopt, the memory as it was.
  std::optional<int> Enrol(const PokeRecord& record);
  /// Forgets `object`: no longer recognised, its views no longer its; `on_retired` is told.
  /// False if it is not known. @throws PokeStoreError.
  bool Forget(int object);

  /// Of ids that something else holds (words, egomap entries), each that is gone is handed
  /// to `on_retired` with the object its views are now (following retirements), as it
  /// would have been when it went: a process killed between a retirement, stored, and
  /// that call loses nothing. @throws PokeStoreError.
  void Reconcile(const std::vector<int>& held);

  std::vector<PokeStore::StoredObject> Objects() const;
  std::optional<PokeStore::StoredObject> Find(int object) const;
  /// `object`'s views as stored, images and all; one whose poke has none is left out.
  /// @throws PokeStoreError.
  std::vector<PokeRecord> Views(const PokeStore::StoredObject& object) const;
  /// What the orientation catalog has learned (CatalogLearning::Summary).
  std::string CatalogSummary() const { return catalog_.Summary(); }
  /// "N objects from M poked views; pair hash X KiB (Y KiB a view); rebuilt in Z ms".
  std::string Summary() const;

 private:
  struct Built {
    std::shared_ptr<recognition::KnownObjects> known;
    std::vector<std::pair<uint64_t, int>> views;  ///< (poke, object) of each view entered
    std::vector<cv::Mat> colours;  ///< and its colours (recognition::ColourHistogram)
  };
  /// What is known, built from the stored objects through the catalog as it is now.
  Built Build();
  /// The stored objects that have views.
  std::vector<PokeStore::StoredObject> Load() const;
  void Publish(std::shared_ptr<recognition::KnownObjects> known);

  PokeStore& store_;
  const CatalogLearning& catalog_;
  OnKnown on_known_;
  OnRetired on_retired_;
  recognition::ViewClusterOptions clusters_;
  mutable std::mutex mutex_;  // held while building: one change at a time
  std::vector<PokeStore::StoredObject> objects_;
  double build_ms_ = 0;
  size_t hash_bytes_ = 0;
};

}  // namespace gazed
