#include "tracking/egomap.h"

#include <chrono>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include <sqlite3.h>

#include "common/option_checks.h"

namespace gazed::tracking {
namespace {

double UnixNow() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// Finalises a statement however the scope ends.
struct Statement {
  sqlite3_stmt* s = nullptr;
  ~Statement() { sqlite3_finalize(s); }
};

}  // namespace

Eigen::Vector3d EgomapEntry::Point(const Eigen::Vector3d& origin_Torso) const {
  return origin_Torso + distance_m * UnitVector(direction);
}

bool EgomapOptions::IsValid(std::string* error) const {
  OptionChecks check;
  check.Require(bin_rad > 0 && bin_rad <= M_PI, "bin_rad", bin_rad, "in (0, pi]");
  check.Finite("origin_Torso", origin_Torso);
  check.InRange("same_similarity", same_similarity, 0.0, 1.0);
  check.InRange("anonymous_keep_s", anonymous_keep_s, 1e-9, 1e9);
  return check.Done(error);
}

Egomap::Egomap(const std::string& path, const Options& options) : path_(path), options_(options) {
  if (std::string error; !options.IsValid(&error)) throw std::invalid_argument("egomap options: " + error);
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) != SQLITE_OK) {
    const std::string reason = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw EgomapError("cannot open the egomap '" + path + "': " + reason +
                      " (check that its directory exists and is writable)");
  }
  sqlite3_busy_timeout(db_, 1000);
  try {
    if (sqlite3_db_readonly(db_, "main") == 1) {
      throw EgomapError("egomap '" + path + "': the file is not writable (opened read-only): fix the"
                        " permissions or choose another path");
    }
    // The first read finds out a file that is not a database; quick_check finds damage.
    Execute("PRAGMA quick_check");
    Execute("CREATE TABLE IF NOT EXISTS egomap ("
            " target TEXT PRIMARY KEY, azimuth REAL NOT NULL, elevation REAL NOT NULL,"
            " distance REAL NOT NULL, azimuth_bin INTEGER NOT NULL, elevation_bin INTEGER NOT NULL,"
            " seen_s REAL NOT NULL, present INTEGER NOT NULL, histogram BLOB NOT NULL)");
    Execute("CREATE INDEX IF NOT EXISTS egomap_bins ON egomap (azimuth_bin, elevation_bin)");
    if (!HasColumn("seen_unix")) Execute("ALTER TABLE egomap ADD COLUMN seen_unix REAL NOT NULL DEFAULT 0");
  } catch (...) {
    sqlite3_close(db_);
    throw;
  }
}

Egomap::~Egomap() { sqlite3_close(db_); }

void Egomap::Fail(const std::string& what) const {
  const int code = sqlite3_extended_errcode(db_);
  std::string advice = "";
  if ((code & 0xff) == SQLITE_NOTADB || (code & 0xff) == SQLITE_CORRUPT) {
    advice = " (the file is not an egomap database or is corrupt: move it aside to start a new map)";
  } else if ((code & 0xff) == SQLITE_READONLY || (code & 0xff) == SQLITE_CANTOPEN || (code & 0xff) == SQLITE_PERM) {
    advice = " (the file or its directory is not writable: fix the permissions or choose another path)";
  }
  throw EgomapError("egomap '" + path_ + "': " + what + ": " + sqlite3_errmsg(db_) + advice);
}

void Egomap::Execute(const std::string& sql) const {
  char* message = nullptr;
  const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message);
  sqlite3_free(message);
  if (rc != SQLITE_OK) Fail("'" + sql.substr(0, 40) + "' failed");
}

bool Egomap::HasColumn(const std::string& column) const {
  Statement st;
  if (sqlite3_prepare_v2(db_, "SELECT 1 FROM pragma_table_info('egomap') WHERE name = ?1", -1, &st.s, nullptr) !=
      SQLITE_OK) {
    Fail("cannot read the table's columns");
  }
  sqlite3_bind_text(st.s, 1, column.c_str(), -1, SQLITE_TRANSIENT);
  return sqlite3_step(st.s) == SQLITE_ROW;
}

std::pair<int, int> Egomap::BinOf(const GazeDirection& d) const {
  return {static_cast<int>(std::floor(d.azimuth_rad / options_.bin_rad)),
          static_cast<int>(std::floor(d.elevation_rad / options_.bin_rad))};
}

bool Egomap::IsAnonymous(const std::string& target) { return target.rfind(kAnonymousPrefix, 0) == 0; }

std::string Egomap::Record(const std::string& target, const Eigen::Vector3d& p_Torso, double time_s,
                           const ColourHistogram& histogram) {
  const std::lock_guard lock(mutex_);
  const Eigen::Vector3d v = p_Torso - options_.origin_Torso;
  const GazeDirection direction = DirectionOf(v);
  const auto [az_bin, el_bin] = BinOf(direction);
  std::string id = target;
  std::vector<std::string> absorbed;  // anonymous sightings of what is now named
  const bool known = Find(target).has_value();
  double nearest = options_.bin_rad;
  for (const EgomapEntry& e : Query("WHERE azimuth_bin BETWEEN ?1 AND ?2 AND elevation_bin BETWEEN ?3 AND ?4", {},
                                    {az_bin - 1, az_bin + 1, el_bin - 1, el_bin + 1})) {
    const double angle = AngleBetween(e.direction, direction);
    if (angle >= options_.bin_rad || e.target == target || e.histogram.Similarity(histogram) < options_.same_similarity) continue;
    if (!IsAnonymous(target)) {
      if (IsAnonymous(e.target)) absorbed.push_back(e.target);
    } else if (!known && angle < nearest) {
      nearest = angle;  // filed under the nearest alike
      id = e.target;
    }
  }
  Execute("BEGIN IMMEDIATE");
  try {
    for (const std::string& gone : absorbed) Remove(gone);
    DropStale(time_s, id);
    Upsert(id, direction, v.norm(), az_bin, el_bin, time_s, histogram);
    Execute("COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
  return id;
}

void Egomap::DropStale(double time_s, const std::string& keep) {
  Statement st;
  const std::string sql = std::string("DELETE FROM egomap WHERE substr(target, 1, ") + std::to_string(std::strlen(kAnonymousPrefix)) +
                          ") = ?1 AND target != ?2 AND (seen_s < ?3 OR seen_s > ?4)";
  if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &st.s, nullptr) != SQLITE_OK) Fail("cannot prepare dropping old entries");
  sqlite3_bind_text(st.s, 1, kAnonymousPrefix, -1, SQLITE_STATIC);
  sqlite3_bind_text(st.s, 2, keep.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_double(st.s, 3, time_s - options_.anonymous_keep_s);
  sqlite3_bind_double(st.s, 4, time_s);
  if (sqlite3_step(st.s) != SQLITE_DONE) Fail("cannot drop old entries");
}

bool Egomap::Remove(const std::string& target) {
  const std::lock_guard lock(mutex_);
  Statement st;
  if (sqlite3_prepare_v2(db_, "DELETE FROM egomap WHERE target = ?1", -1, &st.s, nullptr) != SQLITE_OK) {
    Fail("cannot prepare a removal");
  }
  sqlite3_bind_text(st.s, 1, target.c_str(), -1, SQLITE_TRANSIENT);
  if (sqlite3_step(st.s) != SQLITE_DONE) Fail("cannot remove '" + target + "'");
  return sqlite3_changes(db_) > 0;
}

void Egomap::Upsert(const std::string& id, const GazeDirection& direction, double distance_m, int az_bin, int el_bin,
                    double time_s, const ColourHistogram& histogram) {
  Statement st;
  const char* sql =
      "INSERT INTO egomap (target, azimuth, elevation, distance, azimuth_bin, elevation_bin, seen_s, present,"
      " histogram, seen_unix) VALUES (?1, ?2, ?3, ?4, ?5, ?6, ?7, 1, ?8, ?9) ON CONFLICT(target) DO UPDATE SET"
      " azimuth = ?2, elevation = ?3, distance = ?4, azimuth_bin = ?5, elevation_bin = ?6, seen_s = ?7,"
      " present = 1, histogram = ?8, seen_unix = ?9";
  if (sqlite3_prepare_v2(db_, sql, -1, &st.s, nullptr) != SQLITE_OK) Fail("cannot prepare a sighting");
  sqlite3_bind_text(st.s, 1, id.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_double(st.s, 2, direction.azimuth_rad);
  sqlite3_bind_double(st.s, 3, direction.elevation_rad);
  sqlite3_bind_double(st.s, 4, distance_m);
  sqlite3_bind_int(st.s, 5, az_bin);
  sqlite3_bind_int(st.s, 6, el_bin);
  sqlite3_bind_double(st.s, 7, time_s);
  const std::vector<float>& bins = histogram.bins();
  sqlite3_bind_blob(st.s, 8, bins.data(), static_cast<int>(bins.size() * sizeof(float)), SQLITE_TRANSIENT);
  sqlite3_bind_double(st.s, 9, UnixNow());
  if (sqlite3_step(st.s) != SQLITE_DONE) Fail("cannot record a sighting of '" + id + "'");
}

void Egomap::MarkAbsent(const std::string& target, double time_s) {
  const std::lock_guard lock(mutex_);
  Statement st;
  if (sqlite3_prepare_v2(db_, "UPDATE egomap SET present = 0, seen_s = ?2, seen_unix = ?3 WHERE target = ?1", -1,
                         &st.s, nullptr) != SQLITE_OK) {
    Fail("cannot prepare an absence");
  }
  sqlite3_bind_text(st.s, 1, target.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_double(st.s, 2, time_s);
  sqlite3_bind_double(st.s, 3, UnixNow());
  if (sqlite3_step(st.s) != SQLITE_DONE) Fail("cannot mark '" + target + "' absent");
  if (sqlite3_changes(db_) == 0) throw EgomapError("egomap '" + path_ + "': no target '" + target + "' to mark absent");
}

std::vector<EgomapEntry> Egomap::Query(const std::string& where, const std::vector<std::string>& text,
                                       const std::vector<int>& numbers) const {
  Statement st;
  const std::string sql = "SELECT target, azimuth, elevation, distance, azimuth_bin, elevation_bin, seen_s,"
                          " present, histogram, seen_unix FROM egomap " + where + " ORDER BY target";
  if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &st.s, nullptr) != SQLITE_OK) Fail("cannot read");
  int index = 1;
  for (const std::string& t : text) sqlite3_bind_text(st.s, index++, t.c_str(), -1, SQLITE_TRANSIENT);
  for (int n : numbers) sqlite3_bind_int(st.s, index++, n);
  std::vector<EgomapEntry> entries;
  int rc;
  while ((rc = sqlite3_step(st.s)) == SQLITE_ROW) {
    EgomapEntry e;
    e.target = reinterpret_cast<const char*>(sqlite3_column_text(st.s, 0));
    e.direction = {sqlite3_column_double(st.s, 1), sqlite3_column_double(st.s, 2)};
    e.distance_m = sqlite3_column_double(st.s, 3);
    e.azimuth_bin = sqlite3_column_int(st.s, 4);
    e.elevation_bin = sqlite3_column_int(st.s, 5);
    e.seen_s = sqlite3_column_double(st.s, 6);
    e.present = sqlite3_column_int(st.s, 7) != 0;
    e.seen_unix_s = sqlite3_column_double(st.s, 9);
    std::vector<float> bins(sqlite3_column_bytes(st.s, 8) / sizeof(float));
    if (!bins.empty()) std::memcpy(bins.data(), sqlite3_column_blob(st.s, 8), bins.size() * sizeof(float));
    try {
      e.histogram = ColourHistogram::FromBins(std::move(bins));
    } catch (const std::invalid_argument& error) {
      throw EgomapError("egomap '" + path_ + "': target '" + e.target + "': " + error.what() + " (corrupt entry)");
    }
    entries.push_back(std::move(e));
  }
  if (rc != SQLITE_DONE) Fail("cannot read");
  return entries;
}

std::optional<EgomapEntry> Egomap::Find(const std::string& target) const {
  const std::lock_guard lock(mutex_);
  std::vector<EgomapEntry> found = Query("WHERE target = ?1", {target}, {});
  if (found.empty()) return std::nullopt;
  return found.front();
}

std::vector<EgomapEntry> Egomap::InBin(int azimuth_bin, int elevation_bin) const {
  const std::lock_guard lock(mutex_);
  return Query("WHERE azimuth_bin = ?1 AND elevation_bin = ?2", {}, {azimuth_bin, elevation_bin});
}

std::vector<EgomapEntry> Egomap::entries() const {
  const std::lock_guard lock(mutex_);
  return Query("", {}, {});
}

}  // namespace gazed::tracking
