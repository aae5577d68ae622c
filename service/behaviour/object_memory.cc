#include "service/behaviour/object_memory.h"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "service/base/log.h"
#include "service/stages/recognition_stage.h"

namespace gazed {

ObjectMemory::ObjectMemory(PokeStore& store, const CatalogLearning& catalog, OnKnown on_known)
    : store_(store), catalog_(catalog), on_known_(std::move(on_known)) {
  const std::lock_guard lock(mutex_);
  objects_ = store_.Objects();
  Publish(Build());
}

std::vector<PokeRecord> ObjectMemory::Views(const PokeStore::StoredObject& object) const {
  std::vector<PokeRecord> views;
  for (const uint64_t poke : object.views) {
    std::optional<PokeRecord> view = store_.Get(poke);
    if (view && !view->mask.empty() && !view->contact_rgb.empty()) {
      views.push_back(std::move(*view));
    } else {
      GAZED_LOG(Warn) << ObjectId(object.id) << ": view pokes/" << poke << " has no images any more; left out";
    }
  }
  return views;
}

std::shared_ptr<recognition::KnownObjects> ObjectMemory::Build() {
  const auto start = std::chrono::steady_clock::now();
  auto known = std::make_shared<recognition::KnownObjects>(catalog_.catalog());
  for (const PokeStore::StoredObject& object : objects_) {
    for (const PokeRecord& view : Views(object)) known->enrolment().Restore(object.id, view.contact_rgb, view.mask);
  }
  known->enrolment().Reserve(store_.NextObjectId());
  build_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return known;
}

void ObjectMemory::Publish(std::shared_ptr<recognition::KnownObjects> known) {
  hash_bytes_ = known->enrolment().recogniser().hash().bytes();
  if (on_known_) on_known_(std::move(known));
}

std::optional<int> ObjectMemory::Enrol(const PokeRecord& record) {
  if (record.mask.empty() || record.contact_rgb.empty()) return std::nullopt;
  const std::lock_guard lock(mutex_);
  try {
    std::shared_ptr<recognition::KnownObjects> known = Build();
    const int object = known->enrolment().Enrol(record.contact_rgb, record.mask);
    store_.SaveObjectView(record.number, object);
    objects_ = store_.Objects();
    Publish(std::move(known));
    GAZED_LOG(Info) << record.id() << " is a view of " << ObjectId(object) << " (" << build_ms_ << " ms to rebuild)";
    return object;
  } catch (const std::exception& error) {  // a store that fails, a view the recogniser refuses
    GAZED_LOG(Warn) << record.id() << ": not enrolled in the object memory: " << error.what();
  }
  return std::nullopt;
}

bool ObjectMemory::Forget(int object) {
  const std::lock_guard lock(mutex_);
  if (!store_.ForgetObject(object)) return false;
  objects_ = store_.Objects();
  Publish(Build());
  return true;
}

std::vector<PokeStore::StoredObject> ObjectMemory::Objects() const {
  const std::lock_guard lock(mutex_);
  return objects_;
}

std::optional<PokeStore::StoredObject> ObjectMemory::Find(int object) const {
  const std::lock_guard lock(mutex_);
  const auto found = std::find_if(objects_.begin(), objects_.end(), [&](const auto& o) { return o.id == object; });
  if (found == objects_.end()) return std::nullopt;
  return *found;
}

std::string ObjectMemory::Summary() const {
  const std::lock_guard lock(mutex_);
  size_t views = 0;
  for (const PokeStore::StoredObject& o : objects_) views += o.views.size();
  char text[160];
  std::snprintf(text, sizeof(text), "%zu objects from %zu poked views; pair hash %.0f KiB (%.0f KiB a view); rebuilt in %.0f ms",
                objects_.size(), views, hash_bytes_ / 1024.0, views > 0 ? hash_bytes_ / 1024.0 / static_cast<double>(views) : 0.0,
                build_ms_);
  return text;
}

}  // namespace gazed
