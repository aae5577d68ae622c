#include "service/behaviour/sqlite_file.h"

#include <sqlite3.h>

namespace gazed {

Statement::~Statement() { sqlite3_finalize(s); }

SqliteFile::SqliteFile(const std::string& path, const std::string& what) : path_(path), what_(what) {
  if (sqlite3_open_v2(path.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) != SQLITE_OK) {
    const std::string reason = db_ ? sqlite3_errmsg(db_) : "out of memory";
    sqlite3_close(db_);
    db_ = nullptr;
    throw PokeStoreError("cannot open the " + what + " '" + path + "': " + reason +
                         " (check that its directory exists and is writable)");
  }
  sqlite3_busy_timeout(db_, 1000);
  try {
    if (sqlite3_db_readonly(db_, "main") == 1) {
      throw PokeStoreError(what + " '" + path + "': the file is not writable: fix the permissions or choose another path");
    }
    Execute("PRAGMA quick_check");  // finds a file that is not a database, or damage
    Execute("PRAGMA journal_mode = WAL");
    Execute("PRAGMA synchronous = FULL");
  } catch (...) {
    sqlite3_close(db_);
    throw;
  }
}

SqliteFile::~SqliteFile() { sqlite3_close(db_); }

void SqliteFile::Fail(const std::string& what) const {
  const int code = sqlite3_extended_errcode(db_) & 0xff;
  std::string advice;
  if (code == SQLITE_NOTADB || code == SQLITE_CORRUPT) {
    advice = " (the file is not a " + what_ + " or is corrupt: move it aside to start a new one)";
  } else if (code == SQLITE_FULL) {
    advice = " (the disk is full: free some space; nothing of it was stored)";
  } else if (code == SQLITE_READONLY || code == SQLITE_CANTOPEN || code == SQLITE_PERM) {
    advice = " (the file or its directory is not writable: fix the permissions or choose another path)";
  }
  throw PokeStoreError(what_ + " '" + path_ + "': " + what + ": " + sqlite3_errmsg(db_) + advice);
}

void SqliteFile::Execute(const std::string& sql) const {
  char* message = nullptr;
  const int rc = sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &message);
  sqlite3_free(message);
  if (rc != SQLITE_OK) Fail("'" + sql.substr(0, 40) + "' failed");
}

void SqliteFile::InTransaction(const std::function<void()>& body) const {
  Execute("BEGIN IMMEDIATE");
  try {
    body();
    Execute("COMMIT");
  } catch (...) {
    sqlite3_exec(db_, "ROLLBACK", nullptr, nullptr, nullptr);
    throw;
  }
}

std::string Text(sqlite3_stmt* s, int column) {
  const unsigned char* text = sqlite3_column_text(s, column);
  return text != nullptr ? reinterpret_cast<const char*>(text) : "";
}

}  // namespace gazed
