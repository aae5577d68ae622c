#pragma once

#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "service/behaviour/sqlite_file.h"

namespace gazed {

/// What a word names (thesis 10.2): the thing it was heard for, and how often.
struct WordEntry {
  std::string word;          ///< as kept: lower case, single spaces (Lexicon::Normalise)
  std::string holder;        ///< "objects/<n>" or "person"
  int namings = 0;           ///< consistent namings of `holder` by it, >= 1
  int needed = 3;            ///< namings that make it firm
  int64_t first_unix_ms = 0;  ///< when it was first heard for `holder`
  int64_t last_unix_ms = 0;   ///< when it was last heard for `holder`

  bool firm() const { return namings >= needed; }
};

/// The words in an SQLite file, the poke store's own file (the table `words`) so names
/// persist with the object memory; each change is one transaction, so a killed process
/// loses only a naming not yet answered. Thread-safe.
class WordStore {
 public:
  /// Opens `path` (a file, or ":memory:"). @throws PokeStoreError as PokeStore does.
  explicit WordStore(const std::string& path);
  WordStore(const WordStore&) = delete;
  WordStore& operator=(const WordStore&) = delete;

  /// Every word kept. @throws PokeStoreError.
  std::vector<WordEntry> Load() const;
  /// Keeps `entries` (replacing the same words) and drops `gone`, in one transaction.
  /// @throws PokeStoreError (e.g. the disk is full); then nothing changed.
  void Save(const std::vector<WordEntry>& entries, const std::vector<std::string>& gone = {});

 private:
  SqliteFile file_;
  mutable std::mutex mutex_;
};

}  // namespace gazed
