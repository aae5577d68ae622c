#include "service/behaviour/catalog_learning.h"

#include <cstdio>
#include <stdexcept>

#include "recognition/boundary_samples.h"
#include "recognition/steered_samples.h"
#include "service/base/log.h"

namespace gazed {
namespace {

std::string SummaryOf(const recognition::OrientationCatalog& catalog) {
  const recognition::CatalogCoverage coverage = catalog.Coverage();
  char text[160];
  std::snprintf(text, sizeof(text), "%lld boundary samples, %.1f%% of the %d appearances seen, %.1f%% more one bit from one",
                static_cast<long long>(catalog.samples()), 100.0 * coverage.seen / recognition::kAppearances,
                recognition::kAppearances, 100.0 * coverage.within_one / recognition::kAppearances);
  return text;
}

}  // namespace

CatalogLearning::CatalogLearning(PokeStore& store) : store_(store) {
  Load(kName, catalog_);
  Load(kSteeredName, steered_);
  summary_ = SummaryOf(catalog_);
}

void CatalogLearning::Load(const char* name, recognition::OrientationCatalog& catalog) {
  const std::optional<std::string> bytes = store_.LoadLearned(name);
  if (!bytes) return;
  try {
    catalog = recognition::OrientationCatalog::Deserialise(*bytes);
  } catch (const std::runtime_error& error) {
    GAZED_LOG(Warn) << "poke store '" << store_.path() << "': " << name << ": " << error.what()
                    << ": starting a new one, which replaces it at the next poke";
  }
}

void CatalogLearning::Learn(const PokeRecord& record) {
  if (record.mask.empty() || record.contact_rgb.empty()) return;
  const std::lock_guard lock(mutex_);
  recognition::LearnBoundary(record.contact_rgb, record.mask, catalog_);
  recognition::LearnSteered(record.contact_rgb, steered_);
  summary_ = SummaryOf(catalog_);
  try {
    store_.SaveLearned(kName, catalog_.Serialise());
    store_.SaveLearned(kSteeredName, steered_.Serialise());
  } catch (const PokeStoreError& error) {
    GAZED_LOG(Warn) << record.id() << ": the orientation catalogs were not stored: " << error.what();
  }
}

std::string CatalogLearning::Summary() const {
  const std::lock_guard lock(mutex_);
  return summary_;
}

int64_t CatalogLearning::samples() const {
  const std::lock_guard lock(mutex_);
  return catalog_.samples();
}

recognition::OrientationCatalog CatalogLearning::catalog() const {
  const std::lock_guard lock(mutex_);
  return catalog_;
}

recognition::OrientationCatalog CatalogLearning::steered() const {
  const std::lock_guard lock(mutex_);
  return steered_;
}

}  // namespace gazed
