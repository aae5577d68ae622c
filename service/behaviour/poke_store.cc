#include "service/behaviour/poke_store.h"

#include <algorithm>
#include <chrono>
#include <cstring>
#include <functional>
#include <map>

#include <sqlite3.h>

#include "service/base/png.h"

namespace gazed {
namespace {

constexpr const char* kColumns =
    "number, stage, message, action, who, started_s, finished_s, created_unix_ms, target_x, target_y, target_z,"
    " arm, contact_s, box_x, box_y, box_width, box_height, area_px, centroid_x, centroid_y, hu, histogram,"
    " segment_ms, cycle_s";
constexpr const char* kImageColumns = "mask_png, manipulator_png, before_png, contact_png, evidence_png";
constexpr int kImageCount = 5;
constexpr int kColumnCount = 24;

cv::Mat FromPng(sqlite3_stmt* s, int column) {
  return DecodePng(sqlite3_column_blob(s, column), static_cast<size_t>(sqlite3_column_bytes(s, column)));
}

template <typename T, size_t N>
void BindArray(sqlite3_stmt* s, int column, const std::array<T, N>& values) {
  sqlite3_bind_blob(s, column, values.data(), static_cast<int>(sizeof(T) * N), SQLITE_TRANSIENT);
}

template <typename T, size_t N>
void ReadArray(sqlite3_stmt* s, int column, std::array<T, N>* values) {
  if (sqlite3_column_bytes(s, column) == static_cast<int>(sizeof(T) * N)) {
    std::memcpy(values->data(), sqlite3_column_blob(s, column), sizeof(T) * N);
  }
}

PokeRecord RecordOf(sqlite3_stmt* s, bool with_images) {
  PokeRecord r;
  r.number = static_cast<uint64_t>(sqlite3_column_int64(s, 0));
  r.stage = ParsePokeStage(Text(s, 1)).value_or(PokeStage::kFailed);
  r.message = Text(s, 2);
  r.action = ParsePokeAction(Text(s, 3)).value_or(PokeAction::kSideTap);
  r.who = Text(s, 4);
  r.started_s = sqlite3_column_double(s, 5);
  r.finished_s = sqlite3_column_double(s, 6);
  r.created_unix_ms = sqlite3_column_int64(s, 7);
  r.target_Torso = {sqlite3_column_double(s, 8), sqlite3_column_double(s, 9), sqlite3_column_double(s, 10)};
  r.arm = Text(s, 11);
  r.contact_s = sqlite3_column_double(s, 12);
  r.features.box = {sqlite3_column_int(s, 13), sqlite3_column_int(s, 14), sqlite3_column_int(s, 15),
                    sqlite3_column_int(s, 16)};
  r.features.area_px = sqlite3_column_int(s, 17);
  r.features.centroid = {sqlite3_column_double(s, 18), sqlite3_column_double(s, 19)};
  ReadArray(s, 20, &r.features.hu);
  ReadArray(s, 21, &r.features.histogram);
  r.segment_ms = sqlite3_column_double(s, 22);
  r.cycle_s = sqlite3_column_double(s, 23);
  if (with_images) {
    r.mask = FromPng(s, kColumnCount);
    r.manipulator_mask = FromPng(s, kColumnCount + 1);
    r.before_rgb = FromPng(s, kColumnCount + 2);
    r.contact_rgb = FromPng(s, kColumnCount + 3);
    r.evidence = FromPng(s, kColumnCount + 4);
  }
  return r;
}

}  // namespace

PokeStore::PokeStore(const std::string& path) : file_(path, "poke store"), db_(file_.db()) {
  Execute(std::string("CREATE TABLE IF NOT EXISTS pokes (number INTEGER PRIMARY KEY, stage TEXT NOT NULL,"
                      " message TEXT NOT NULL, action TEXT NOT NULL, who TEXT NOT NULL, started_s REAL, finished_s REAL,"
                      " created_unix_ms INTEGER, target_x REAL, target_y REAL, target_z REAL, arm TEXT, contact_s REAL,"
                      " box_x INTEGER, box_y INTEGER, box_width INTEGER, box_height INTEGER, area_px INTEGER,"
                      " centroid_x REAL, centroid_y REAL, hu BLOB, histogram BLOB, segment_ms REAL, cycle_s REAL,"
                      " mask_png BLOB, manipulator_png BLOB, before_png BLOB, contact_png BLOB, evidence_png BLOB)"));
  // The numbers handed out, so one given to a poke lost in a crash is not reused.
  Execute("CREATE TABLE IF NOT EXISTS poke_numbers (last INTEGER NOT NULL)");
  Execute("INSERT INTO poke_numbers SELECT 0 WHERE NOT EXISTS (SELECT 1 FROM poke_numbers)");
  Execute("CREATE TABLE IF NOT EXISTS learned (name TEXT PRIMARY KEY, bytes BLOB NOT NULL)");
  // The object memory: views are pokes, so their images are stored once, in `pokes`.
  Execute("CREATE TABLE IF NOT EXISTS objects (id INTEGER PRIMARY KEY, created_unix_ms INTEGER NOT NULL,"
          " forgotten INTEGER NOT NULL DEFAULT 0)");
  Execute("CREATE TABLE IF NOT EXISTS object_views (poke INTEGER PRIMARY KEY, object INTEGER NOT NULL)");
  // What became of each object gone (successor NULL: forgotten), kept with the change that
  // made it go, so whatever else names the object (words, egomap entries) can follow it.
  Execute("CREATE TABLE IF NOT EXISTS object_fates (id INTEGER PRIMARY KEY, successor INTEGER)");
}

uint64_t PokeStore::NextNumber() {
  const std::lock_guard lock(mutex_);
  // The highest stored number too: a store from before poke_numbers, or copied pokes.
  Execute("UPDATE poke_numbers SET last = MAX(last, (SELECT COALESCE(MAX(number), 0) FROM pokes)) + 1");
  Statement st;
  if (sqlite3_prepare_v2(db_, "SELECT last FROM poke_numbers", -1, &st.s, nullptr) != SQLITE_OK ||
      sqlite3_step(st.s) != SQLITE_ROW) {
    Fail("cannot read the last poke number");
  }
  return static_cast<uint64_t>(sqlite3_column_int64(st.s, 0));
}

void PokeStore::Save(const PokeRecord& r) {
  const std::lock_guard lock(mutex_);
  Statement st;
  const std::string sql = std::string("INSERT OR REPLACE INTO pokes (") + kColumns + ", " + kImageColumns +
                          ") VALUES (" + [] {
                            std::string marks;
                            for (int i = 1; i <= kColumnCount + kImageCount; ++i) marks += (i > 1 ? ", ?" : "?") + std::to_string(i);
                            return marks;
                          }() + ")";
  if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &st.s, nullptr) != SQLITE_OK) Fail("cannot prepare the insert");
  sqlite3_bind_int64(st.s, 1, static_cast<sqlite3_int64>(r.number));
  sqlite3_bind_text(st.s, 2, PokeStageName(r.stage), -1, SQLITE_STATIC);
  sqlite3_bind_text(st.s, 3, r.message.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(st.s, 4, PokeActionName(r.action), -1, SQLITE_STATIC);
  sqlite3_bind_text(st.s, 5, r.who.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_double(st.s, 6, r.started_s);
  sqlite3_bind_double(st.s, 7, r.finished_s);
  sqlite3_bind_int64(st.s, 8, r.created_unix_ms);
  for (int i = 0; i < 3; ++i) sqlite3_bind_double(st.s, 9 + i, r.target_Torso[i]);
  sqlite3_bind_text(st.s, 12, r.arm.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_double(st.s, 13, r.contact_s);
  const cv::Rect& box = r.features.box;
  sqlite3_bind_int(st.s, 14, box.x);
  sqlite3_bind_int(st.s, 15, box.y);
  sqlite3_bind_int(st.s, 16, box.width);
  sqlite3_bind_int(st.s, 17, box.height);
  sqlite3_bind_int(st.s, 18, r.features.area_px);
  sqlite3_bind_double(st.s, 19, r.features.centroid.x);
  sqlite3_bind_double(st.s, 20, r.features.centroid.y);
  BindArray(st.s, 21, r.features.hu);
  BindArray(st.s, 22, r.features.histogram);
  sqlite3_bind_double(st.s, 23, r.segment_ms);
  sqlite3_bind_double(st.s, 24, r.cycle_s);
  const cv::Mat* images[kImageCount] = {&r.mask, &r.manipulator_mask, &r.before_rgb, &r.contact_rgb, &r.evidence};
  for (int i = 0; i < kImageCount; ++i) {
    const std::string png = EncodePng(*images[i]);
    if (png.empty()) {
      sqlite3_bind_null(st.s, kColumnCount + 1 + i);
    } else {
      sqlite3_bind_blob(st.s, kColumnCount + 1 + i, png.data(), static_cast<int>(png.size()), SQLITE_TRANSIENT);
    }
  }
  // One statement is one transaction: all of the poke is stored, or none of it.
  if (sqlite3_step(st.s) != SQLITE_DONE) Fail("cannot store " + r.id());
}

std::optional<PokeRecord> PokeStore::Get(uint64_t number, bool with_images) const {
  const std::lock_guard lock(mutex_);
  Statement st;
  const std::string sql = std::string("SELECT ") + kColumns + (with_images ? std::string(", ") + kImageColumns : "") +
                          " FROM pokes WHERE number = ?1";
  if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &st.s, nullptr) != SQLITE_OK) Fail("cannot read the pokes");
  sqlite3_bind_int64(st.s, 1, static_cast<sqlite3_int64>(number));
  const int rc = sqlite3_step(st.s);
  if (rc == SQLITE_DONE) return std::nullopt;
  if (rc != SQLITE_ROW) Fail("cannot read pokes/" + std::to_string(number));
  return RecordOf(st.s, with_images);
}

std::vector<PokeRecord> PokeStore::List(uint64_t before, int limit) const {
  const std::lock_guard lock(mutex_);
  Statement st;
  const std::string sql = std::string("SELECT ") + kColumns + " FROM pokes WHERE ?1 = 0 OR number < ?1 ORDER BY number DESC LIMIT ?2";
  if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &st.s, nullptr) != SQLITE_OK) Fail("cannot list the pokes");
  sqlite3_bind_int64(st.s, 1, static_cast<sqlite3_int64>(before));
  sqlite3_bind_int(st.s, 2, limit);
  std::vector<PokeRecord> records;
  int rc;
  while ((rc = sqlite3_step(st.s)) == SQLITE_ROW) records.push_back(RecordOf(st.s, false));
  if (rc != SQLITE_DONE) Fail("cannot list the pokes");
  return records;
}

int64_t PokeStore::StoredBytes(uint64_t number) const {
  const std::lock_guard lock(mutex_);
  Statement st;
  if (sqlite3_prepare_v2(db_,
                         "SELECT COALESCE(LENGTH(mask_png), 0) + COALESCE(LENGTH(manipulator_png), 0) +"
                         " COALESCE(LENGTH(before_png), 0) + COALESCE(LENGTH(contact_png), 0) + COALESCE(LENGTH(evidence_png), 0) +"
                         " COALESCE(LENGTH(hu), 0) + COALESCE(LENGTH(histogram), 0) FROM pokes WHERE number = ?1",
                         -1, &st.s, nullptr) != SQLITE_OK) {
    Fail("cannot size the pokes");
  }
  sqlite3_bind_int64(st.s, 1, static_cast<sqlite3_int64>(number));
  return sqlite3_step(st.s) == SQLITE_ROW ? sqlite3_column_int64(st.s, 0) : 0;
}

void PokeStore::SaveLearned(const std::string& name, const std::string& bytes) {
  const std::lock_guard lock(mutex_);
  Statement st;
  if (sqlite3_prepare_v2(db_, "INSERT OR REPLACE INTO learned (name, bytes) VALUES (?, ?)", -1, &st.s, nullptr) != SQLITE_OK) {
    Fail("cannot prepare the learned state's insert");
  }
  sqlite3_bind_text(st.s, 1, name.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_blob(st.s, 2, bytes.data(), static_cast<int>(bytes.size()), SQLITE_TRANSIENT);
  if (sqlite3_step(st.s) != SQLITE_DONE) Fail("cannot store the learned '" + name + "'");
}

std::optional<std::string> PokeStore::LoadLearned(const std::string& name) const {
  const std::lock_guard lock(mutex_);
  Statement st;
  if (sqlite3_prepare_v2(db_, "SELECT bytes FROM learned WHERE name = ?", -1, &st.s, nullptr) != SQLITE_OK) {
    Fail("cannot read the learned state");
  }
  sqlite3_bind_text(st.s, 1, name.c_str(), -1, SQLITE_TRANSIENT);
  const int rc = sqlite3_step(st.s);
  if (rc == SQLITE_DONE) return std::nullopt;
  if (rc != SQLITE_ROW) Fail("cannot read the learned '" + name + "'");
  const auto* data = static_cast<const char*>(sqlite3_column_blob(st.s, 0));
  return std::string(data ? data : "", static_cast<size_t>(sqlite3_column_bytes(st.s, 0)));
}

std::vector<PokeStore::Retirement> PokeStore::SaveObjectViews(const std::vector<std::pair<uint64_t, int>>& views) {
  const std::lock_guard lock(mutex_);
  std::vector<Retirement> retired;
  InTransaction([&] {
    Statement was, make, file, left, fate;
    if (sqlite3_prepare_v2(db_, "SELECT object FROM object_views WHERE poke = ?", -1, &was.s, nullptr) != SQLITE_OK ||
        sqlite3_prepare_v2(db_, "INSERT OR IGNORE INTO objects (id, created_unix_ms) VALUES (?, ?)", -1, &make.s,
                           nullptr) != SQLITE_OK ||
        sqlite3_prepare_v2(db_, "INSERT OR REPLACE INTO object_views (poke, object) VALUES (?, ?)", -1, &file.s,
                           nullptr) != SQLITE_OK ||
        sqlite3_prepare_v2(db_, "SELECT COUNT(*) FROM object_views WHERE object = ?", -1, &left.s, nullptr) != SQLITE_OK ||
        sqlite3_prepare_v2(db_, "INSERT OR REPLACE INTO object_fates (id, successor) VALUES (?, ?)", -1, &fate.s,
                           nullptr) != SQLITE_OK) {
      Fail("cannot prepare an object view's insert");
    }
    const int64_t now_ms =
        std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
    std::map<int, std::map<int, int>> moved;  // from object -> (to object -> views)
    for (const auto& [poke, object] : views) {
      sqlite3_reset(was.s);
      sqlite3_reset(make.s);
      sqlite3_reset(file.s);
      sqlite3_bind_int64(was.s, 1, static_cast<sqlite3_int64>(poke));
      const int rc = sqlite3_step(was.s);
      if (rc == SQLITE_ROW && sqlite3_column_int(was.s, 0) != object) ++moved[sqlite3_column_int(was.s, 0)][object];
      if (rc != SQLITE_ROW && rc != SQLITE_DONE) Fail("cannot read where pokes/" + std::to_string(poke) + " is filed");
      sqlite3_bind_int(make.s, 1, object);
      sqlite3_bind_int64(make.s, 2, now_ms);
      sqlite3_bind_int64(file.s, 1, static_cast<sqlite3_int64>(poke));
      sqlite3_bind_int(file.s, 2, object);
      if (sqlite3_step(make.s) != SQLITE_DONE || sqlite3_step(file.s) != SQLITE_DONE) {
        Fail("cannot file pokes/" + std::to_string(poke) + " under object " + std::to_string(object));
      }
    }
    for (const auto& [from, to] : moved) {
      sqlite3_reset(left.s);
      sqlite3_bind_int(left.s, 1, from);
      if (sqlite3_step(left.s) != SQLITE_ROW) Fail("cannot count object " + std::to_string(from) + "'s views");
      if (sqlite3_column_int(left.s, 0) > 0) continue;
      const int successor =
          std::max_element(to.begin(), to.end(), [](const auto& a, const auto& b) { return a.second < b.second; })->first;
      sqlite3_reset(fate.s);
      sqlite3_bind_int(fate.s, 1, from);
      sqlite3_bind_int(fate.s, 2, successor);
      if (sqlite3_step(fate.s) != SQLITE_DONE) Fail("cannot retire object " + std::to_string(from));
      retired.emplace_back(from, successor);
    }
  });
  return retired;
}

std::map<int, std::optional<int>> PokeStore::Fates() const {
  const std::lock_guard lock(mutex_);
  Statement st;
  if (sqlite3_prepare_v2(db_, "SELECT id, successor FROM object_fates", -1, &st.s, nullptr) != SQLITE_OK) {
    Fail("cannot read the objects' fates");
  }
  std::map<int, std::optional<int>> fates;
  int rc;
  while ((rc = sqlite3_step(st.s)) == SQLITE_ROW) {
    fates[sqlite3_column_int(st.s, 0)] =
        sqlite3_column_type(st.s, 1) == SQLITE_NULL ? std::nullopt : std::optional<int>(sqlite3_column_int(st.s, 1));
  }
  if (rc != SQLITE_DONE) Fail("cannot read the objects' fates");
  return fates;
}

std::vector<PokeStore::StoredObject> PokeStore::Objects() const {
  const std::lock_guard lock(mutex_);
  Statement st;
  if (sqlite3_prepare_v2(db_,
                         "SELECT objects.id, objects.created_unix_ms, object_views.poke FROM objects LEFT JOIN object_views"
                         " ON object_views.object = objects.id WHERE objects.forgotten = 0"
                         " ORDER BY objects.id, object_views.rowid",
                         -1, &st.s, nullptr) != SQLITE_OK) {
    Fail("cannot read the objects");
  }
  std::vector<StoredObject> objects;
  int rc;
  while ((rc = sqlite3_step(st.s)) == SQLITE_ROW) {
    const int id = sqlite3_column_int(st.s, 0);
    if (objects.empty() || objects.back().id != id) objects.push_back({id, sqlite3_column_int64(st.s, 1), {}});
    if (sqlite3_column_type(st.s, 2) != SQLITE_NULL) objects.back().views.push_back(static_cast<uint64_t>(sqlite3_column_int64(st.s, 2)));
  }
  if (rc != SQLITE_DONE) Fail("cannot read the objects");
  return objects;
}

int PokeStore::NextObjectId() const {
  const std::lock_guard lock(mutex_);
  Statement st;
  if (sqlite3_prepare_v2(db_, "SELECT COALESCE(MAX(id) + 1, 0) FROM objects", -1, &st.s, nullptr) != SQLITE_OK ||
      sqlite3_step(st.s) != SQLITE_ROW) {
    Fail("cannot read the object ids");
  }
  return sqlite3_column_int(st.s, 0);
}

bool PokeStore::ForgetObject(int object) {
  const std::lock_guard lock(mutex_);
  bool known = false;
  InTransaction([&] {
    Statement mark, drop, fate;
    if (sqlite3_prepare_v2(db_, "UPDATE objects SET forgotten = 1 WHERE id = ? AND forgotten = 0", -1, &mark.s,
                           nullptr) != SQLITE_OK ||
        sqlite3_prepare_v2(db_, "DELETE FROM object_views WHERE object = ?", -1, &drop.s, nullptr) != SQLITE_OK ||
        sqlite3_prepare_v2(db_, "INSERT OR REPLACE INTO object_fates (id, successor) VALUES (?, NULL)", -1, &fate.s,
                           nullptr) != SQLITE_OK) {
      Fail("cannot prepare forgetting an object");
    }
    sqlite3_bind_int(mark.s, 1, object);
    sqlite3_bind_int(drop.s, 1, object);
    sqlite3_bind_int(fate.s, 1, object);
    if (sqlite3_step(mark.s) != SQLITE_DONE) Fail("cannot forget object " + std::to_string(object));
    known = sqlite3_changes(db_) > 0;
    if (sqlite3_step(drop.s) != SQLITE_DONE) Fail("cannot forget object " + std::to_string(object) + "'s views");
    if (known && sqlite3_step(fate.s) != SQLITE_DONE) Fail("cannot keep object " + std::to_string(object) + "'s fate");
  });
  return known;
}

}  // namespace gazed
