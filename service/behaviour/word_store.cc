#include "service/behaviour/word_store.h"

#include <sqlite3.h>

namespace gazed {

WordStore::WordStore(const std::string& path) : file_(path, "poke store") {
  file_.Execute("CREATE TABLE IF NOT EXISTS words (word TEXT PRIMARY KEY, holder TEXT NOT NULL, namings INTEGER NOT NULL,"
                " needed INTEGER NOT NULL, first_unix_ms INTEGER NOT NULL, last_unix_ms INTEGER NOT NULL)");
}

std::vector<WordEntry> WordStore::Load() const {
  const std::lock_guard lock(mutex_);
  Statement st;
  if (sqlite3_prepare_v2(file_.db(), "SELECT word, holder, namings, needed, first_unix_ms, last_unix_ms FROM words ORDER BY word",
                         -1, &st.s, nullptr) != SQLITE_OK) {
    file_.Fail("cannot read the words");
  }
  std::vector<WordEntry> words;
  int rc = SQLITE_ROW;
  while ((rc = sqlite3_step(st.s)) == SQLITE_ROW) {
    words.push_back({Text(st.s, 0), Text(st.s, 1), sqlite3_column_int(st.s, 2), sqlite3_column_int(st.s, 3),
                     sqlite3_column_int64(st.s, 4), sqlite3_column_int64(st.s, 5)});
  }
  if (rc != SQLITE_DONE) file_.Fail("cannot read the words");
  return words;
}

void WordStore::Save(const std::vector<WordEntry>& entries, const std::vector<std::string>& gone) {
  const std::lock_guard lock(mutex_);
  file_.InTransaction([&] {
    Statement keep, drop;
    if (sqlite3_prepare_v2(file_.db(), "INSERT OR REPLACE INTO words VALUES (?, ?, ?, ?, ?, ?)", -1, &keep.s, nullptr) != SQLITE_OK ||
        sqlite3_prepare_v2(file_.db(), "DELETE FROM words WHERE word = ?", -1, &drop.s, nullptr) != SQLITE_OK) {
      file_.Fail("cannot prepare a word's change");
    }
    for (const std::string& word : gone) {
      sqlite3_reset(drop.s);
      sqlite3_bind_text(drop.s, 1, word.c_str(), -1, SQLITE_TRANSIENT);
      if (sqlite3_step(drop.s) != SQLITE_DONE) file_.Fail("cannot drop the word '" + word + "'");
    }
    for (const WordEntry& e : entries) {
      sqlite3_reset(keep.s);
      sqlite3_bind_text(keep.s, 1, e.word.c_str(), -1, SQLITE_TRANSIENT);
      sqlite3_bind_text(keep.s, 2, e.holder.c_str(), -1, SQLITE_TRANSIENT);
      sqlite3_bind_int(keep.s, 3, e.namings);
      sqlite3_bind_int(keep.s, 4, e.needed);
      sqlite3_bind_int64(keep.s, 5, e.first_unix_ms);
      sqlite3_bind_int64(keep.s, 6, e.last_unix_ms);
      if (sqlite3_step(keep.s) != SQLITE_DONE) file_.Fail("cannot keep the word '" + e.word + "'");
    }
  });
}

}  // namespace gazed
