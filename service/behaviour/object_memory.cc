#include "service/behaviour/object_memory.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "service/base/log.h"
#include "service/stages/recognition_stage.h"

namespace gazed {

ObjectMemory::ObjectMemory(PokeStore& store, const CatalogLearning& catalog, OnKnown on_known, OnRetired on_retired,
                           const recognition::ViewClusterOptions& clusters)
    : store_(store), catalog_(catalog), on_known_(std::move(on_known)), on_retired_(std::move(on_retired)),
      clusters_(clusters) {
  if (std::string why; !clusters.IsValid(&why)) throw std::invalid_argument("ViewClusterOptions: " + why);
  const std::lock_guard lock(mutex_);
  objects_ = Load();
  Publish(Build().known);
}

std::vector<PokeStore::StoredObject> ObjectMemory::Load() const {
  std::vector<PokeStore::StoredObject> objects = store_.Objects();
  objects.erase(std::remove_if(objects.begin(), objects.end(), [](const auto& o) { return o.views.empty(); }), objects.end());
  return objects;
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

ObjectMemory::Built ObjectMemory::Build() {
  const auto start = std::chrono::steady_clock::now();
  Built built{std::make_shared<recognition::KnownObjects>(catalog_.catalog(), catalog_.steered()), {}, {}};
  for (const PokeStore::StoredObject& object : objects_) {
    for (const PokeRecord& view : Views(object)) {
      built.known->enrolment().Restore(object.id, view.contact_rgb, view.mask);
      built.views.emplace_back(view.number, object.id);
      built.colours.push_back(recognition::ColourHistogram(view.contact_rgb, view.mask));
    }
  }
  built.known->enrolment().Reserve(store_.NextObjectId());
  build_ms_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return built;
}

void ObjectMemory::Publish(std::shared_ptr<recognition::KnownObjects> known) {
  hash_bytes_ = known->enrolment().recogniser().hash().bytes();
  if (on_known_) on_known_(std::move(known));
}

std::optional<int> ObjectMemory::Enrol(const PokeRecord& record) {
  if (record.mask.empty() || record.contact_rgb.empty()) return std::nullopt;
  const std::lock_guard lock(mutex_);
  std::vector<PokeStore::Retirement> retired;
  int object = -1;
  try {
    Built built = Build();
    const int enrolled_as = built.known->enrolment().Enrol(record.contact_rgb, record.mask);
    built.views.emplace_back(record.number, enrolled_as);
    built.colours.push_back(recognition::ColourHistogram(record.contact_rgb, record.mask));
    std::vector<int> enrolled;
    for (const auto& view : built.views) enrolled.push_back(view.second);
    const std::vector<int> ids = recognition::StableIds(recognition::ClusterViews(built.colours, clusters_), enrolled,
                                                        std::max(store_.NextObjectId(), enrolled_as + 1));
    object = ids.back();
    std::vector<std::pair<uint64_t, int>> filed{{record.number, object}};  // and the views clustering moved
    for (size_t i = 0; i + 1 < ids.size(); ++i) {
      if (ids[i] != enrolled[i]) filed.emplace_back(built.views[i].first, ids[i]);
    }
    retired = store_.SaveObjectViews(filed);
    objects_ = Load();
    // Unless clustering left every view where enrolment put it, enter them under their ids.
    Publish(filed.size() == 1 && object == enrolled_as ? std::move(built.known) : Build().known);
    GAZED_LOG(Info) << record.id() << " is a view of " << ObjectId(object) << " (" << build_ms_ << " ms to rebuild; "
                    << filed.size() - 1 << " other views moved by clustering them all again)";
  } catch (const std::exception& error) {  // a store that fails, a view the recogniser refuses
    GAZED_LOG(Warn) << record.id() << ": not enrolled in the object memory: " << error.what();
    return std::nullopt;
  }
  for (const auto& [id, into] : retired) {
    GAZED_LOG(Info) << ObjectId(id) << " is retired: its views are " << (into ? ObjectId(*into) : "another object") << "'s";
    if (on_retired_) on_retired_(id, into);
  }
  return object;
}

bool ObjectMemory::Forget(int object) {
  {
    const std::lock_guard lock(mutex_);
    if (!store_.ForgetObject(object)) return false;
    objects_ = Load();
    Publish(Build().known);
  }
  if (on_retired_) on_retired_(object, std::nullopt);
  return true;
}

void ObjectMemory::Reconcile(const std::vector<int>& held) {
  std::vector<PokeStore::Retirement> gone;
  {
    const std::lock_guard lock(mutex_);
    const std::map<int, std::optional<int>> fates = store_.Fates();
    const auto alive = [&](int id) { return std::any_of(objects_.begin(), objects_.end(), [&](const auto& o) { return o.id == id; }); };
    for (const int id : held) {
      if (alive(id)) continue;
      std::optional<int> now = id;  // follow its successors to one alive: none if one was forgotten
      for (size_t hops = 0; now && !alive(*now) && hops <= fates.size(); ++hops) {
        const auto fate = fates.find(*now);
        now = fate == fates.end() ? std::nullopt : fate->second;
      }
      gone.emplace_back(id, now && alive(*now) ? now : std::nullopt);
    }
  }
  for (const auto& [id, into] : gone) {
    GAZED_LOG(Info) << ObjectId(id) << " is gone; what names it follows it: " << (into ? "to " + ObjectId(*into) : "it was forgotten");
    if (on_retired_) on_retired_(id, into);
  }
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
