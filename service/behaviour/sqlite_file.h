#pragma once

#include <functional>
#include <string>

#include "service/behaviour/poke_store_error.h"

struct sqlite3;
struct sqlite3_stmt;

namespace gazed {

/// Finalises a statement however the scope ends.
struct Statement {
  sqlite3_stmt* s = nullptr;
  ~Statement();
};

/// An SQLite file opened for what the robot learns: checked, in WAL with full sync, so a
/// killed process loses no committed transaction. Errors become PokeStoreError saying what
/// to do (a corrupt file, a full disk, no permission). Not thread-safe: its owner locks.
class SqliteFile {
 public:
  /// Opens or creates `path` (a file, or ":memory:"); `what` names it in errors ("poke
  /// store"). @throws PokeStoreError for a file that cannot be opened or written, or is
  /// not a database.
  SqliteFile(const std::string& path, const std::string& what);
  ~SqliteFile();
  SqliteFile(const SqliteFile&) = delete;
  SqliteFile& operator=(const SqliteFile&) = delete;

  sqlite3* db() const { return db_; }
  const std::string& path() const { return path_; }
  /// @throws PokeStoreError naming `sql` if it fails.
  void Execute(const std::string& sql) const;
  /// Runs `body` in one transaction, rolled back if it throws.
  void InTransaction(const std::function<void()>& body) const;
  /// Throws `what` failed, with SQLite's reason and advice for the user.
  [[noreturn]] void Fail(const std::string& what) const;

 private:
  std::string path_, what_;
  sqlite3* db_ = nullptr;
};

/// Column `column` of the row `s` is on as text ("" for NULL).
std::string Text(sqlite3_stmt* s, int column);

}  // namespace gazed
