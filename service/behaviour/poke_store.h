#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "service/behaviour/poke_record.h"
#include "service/behaviour/sqlite_file.h"

struct sqlite3;

namespace gazed {

/// Finished pokes in an SQLite file (WAL), each with its images as PNG, written in one
/// transaction: a killed process loses at most the poke in flight. Thread-safe.
class PokeStore {
 public:
  /// Opens or creates the store at `path` (a file, or ":memory:"). @throws PokeStoreError
  /// for a file that cannot be opened, written, or is not a poke store.
  explicit PokeStore(const std::string& path);
  PokeStore(const PokeStore&) = delete;
  PokeStore& operator=(const PokeStore&) = delete;

  /// A number no poke had, kept across restarts. @throws PokeStoreError.
  uint64_t NextNumber();
  /// Stores a finished poke (IsFinal(record.stage)), replacing one of the same number.
  /// @throws PokeStoreError (e.g. the disk is full); then nothing of it is stored.
  void Save(const PokeRecord& record);
  /// The poke `number`, with its images if `with_images`; nullopt if none.
  std::optional<PokeRecord> Get(uint64_t number, bool with_images = true) const;
  /// Up to `limit` pokes numbered below `before` (0: any), newest first, without images.
  std::vector<PokeRecord> List(uint64_t before, int limit) const;
  /// Bytes held for `number`'s images and features; 0 if there is no such poke.
  int64_t StoredBytes(uint64_t number) const;
  /// Keeps what the pokes taught (e.g. the orientation catalog) under `name`, replacing
  /// what was there, in one statement. @throws PokeStoreError.
  void SaveLearned(const std::string& name, const std::string& bytes);
  /// What SaveLearned kept under `name`; nullopt if nothing. @throws PokeStoreError.
  std::optional<std::string> LoadLearned(const std::string& name) const;

  /// An object of the object memory: its id (never reused) and the pokes that are its views.
  struct StoredObject {
    int id = 0;
    int64_t created_unix_ms = 0;  ///< when its first view was enrolled
    std::vector<uint64_t> views;  ///< poke numbers, in the order they were filed
  };
  /// An object left with no views by a move retires into the one most of them went to.
  using Retirement = std::pair<int, std::optional<int>>;
  /// Files each poke's view under its object (poke, object), in place of where it was
  /// filed before, making the objects that are new, and records each object the moves
  /// leave with no views as retired, in one transaction; returns those. @throws PokeStoreError.
  std::vector<Retirement> SaveObjectViews(const std::vector<std::pair<uint64_t, int>>& views);
  /// What became of each object gone: retired into another (which may have gone since), or
  /// forgotten (none). @throws PokeStoreError.
  std::map<int, std::optional<int>> Fates() const;
  /// The objects not forgotten, by id. @throws PokeStoreError.
  std::vector<StoredObject> Objects() const;
  /// One more than the highest object id ever given, forgotten ones included.
  int NextObjectId() const;
  /// Forgets `object`: its views are no longer its (the pokes stay), its id is not given
  /// again and its fate is kept. False if there is no such object. @throws PokeStoreError.
  bool ForgetObject(int object);

  const std::string& path() const { return file_.path(); }

 private:
  [[noreturn]] void Fail(const std::string& what) const { file_.Fail(what); }
  void Execute(const std::string& sql) const { file_.Execute(sql); }
  /// Runs `body` in one transaction, rolled back if it throws. Call with mutex_ held.
  void InTransaction(const std::function<void()>& body) const { file_.InTransaction(body); }

  SqliteFile file_;
  sqlite3* db_;  // file_'s
  mutable std::mutex mutex_;
};

}  // namespace gazed
