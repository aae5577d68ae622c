#include "service/behaviour/lexicon.h"

#include <algorithm>
#include <cctype>
#include <chrono>

namespace gazed {
namespace {

int64_t NowUnixMs() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
}

std::string Describe(const WordEntry& e) {
  return e.firm() ? "firm, " + std::to_string(e.namings) + " namings"
                  : std::to_string(e.namings) + " of " + std::to_string(e.needed) + " namings";
}

}  // namespace

Lexicon::Lexicon(WordStore& store, OnChange on_change) : store_(store), on_change_(std::move(on_change)) {
  for (WordEntry& e : store_.Load()) words_[e.word] = std::move(e);
}

std::string Lexicon::Normalise(const std::string& word) {
  std::string kept;
  for (const char c : word) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isspace(u)) {
      if (!kept.empty() && kept.back() != ' ') kept += ' ';
    } else if (std::isalnum(u) || c == '-' || c == '\'' || u >= 0x80) {  // >= 0x80: UTF-8 letters
      kept += static_cast<char>(std::tolower(u));
    } else {
      throw NamingError(NamingError::Code::kInvalid, std::string("a word has letters, digits, spaces, '-' and '\\'' only; '") +
                                                         word + "' has '" + c + "'");
    }
  }
  if (!kept.empty() && kept.back() == ' ') kept.pop_back();
  if (kept.empty()) throw NamingError(NamingError::Code::kInvalid, "a word is needed: it is empty");
  if (kept.size() > kMaxWordBytes) {
    throw NamingError(NamingError::Code::kInvalid, "a word is at most " + std::to_string(kMaxWordBytes) + " bytes; '" +
                                                       kept.substr(0, kMaxWordBytes) + "...' has " + std::to_string(kept.size()));
  }
  return kept;
}

int Lexicon::NeededFor(const std::string& holder) const {
  const bool named = std::any_of(words_.begin(), words_.end(), [&](const auto& w) { return w.second.holder == holder && w.second.firm(); });
  return kFirmNamings + (named ? kExclusivityExtra : 0);
}

Naming Lexicon::Name(const std::string& word, const std::string& holder, NamingMode mode) {
  const std::string kept = Normalise(word);
  const std::lock_guard lock(mutex_);
  const int64_t now = NowUnixMs();
  const auto found = words_.find(kept);
  Naming naming;
  if (found != words_.end() && found->second.holder == holder) {
    naming.entry = found->second;
    const bool was_firm = naming.entry.firm();
    if (mode == NamingMode::kCorrect) {
      naming.entry.namings = std::max(naming.entry.namings, naming.entry.needed);
    } else {
      ++naming.entry.namings;
    }
    naming.entry.last_unix_ms = now;
    naming.change = was_firm ? "confirmed" : naming.entry.firm() ? "made firm" : "associated";
  } else {
    if (found != words_.end()) {
      const WordEntry& held = found->second;
      if (mode == NamingMode::kHear) {
        throw NamingError(NamingError::Code::kConflict,
                          "'" + kept + "' names " + held.holder + " (" + Describe(held) + "), not " + holder +
                              ": to give it to " + holder + " name it with move, or with correct if " + held.holder +
                              " was wrong (gazectl name '" + kept + "' --move or --correct)",
                          held.holder);
      }
      naming.previous_holder = held.holder;
    }
    naming.entry = {kept, holder, 1, NeededFor(holder), now, now};
    if (mode == NamingMode::kCorrect) naming.entry.namings = naming.entry.needed;
    naming.change = naming.previous_holder.empty() ? (naming.entry.firm() ? "made firm" : "associated")
                                                   : (mode == NamingMode::kCorrect ? "corrected" : "moved");
  }
  store_.Save({naming.entry});
  words_[kept] = naming.entry;
  if (on_change_) on_change_(naming.change, naming.entry);
  return naming;
}

WordEntry Lexicon::Forget(const std::string& word) {
  const std::string kept = Normalise(word);
  const std::lock_guard lock(mutex_);
  const auto found = words_.find(kept);
  if (found == words_.end()) {
    throw NamingError(NamingError::Code::kUnknownWord, "'" + kept + "' names nothing: there is nothing to forget");
  }
  store_.Save({}, {kept});
  const WordEntry gone = found->second;
  words_.erase(found);
  if (on_change_) on_change_("forgotten", gone);
  return gone;
}

std::optional<WordEntry> Lexicon::Find(const std::string& word) const {
  const std::string kept = Normalise(word);
  const std::lock_guard lock(mutex_);
  const auto found = words_.find(kept);
  if (found == words_.end()) return std::nullopt;
  return found->second;
}

std::vector<WordEntry> Lexicon::Words(const std::string& holder) const {
  const std::lock_guard lock(mutex_);
  std::vector<WordEntry> words;
  for (const auto& [word, e] : words_) {
    if (holder.empty() || e.holder == holder) words.push_back(e);
  }
  return words;
}

std::vector<WordEntry> Lexicon::DropHolder(const std::string& holder) {
  std::vector<WordEntry> dropped = Words(holder);
  std::vector<std::string> gone;
  for (const WordEntry& e : dropped) gone.push_back(e.word);
  const std::lock_guard lock(mutex_);
  store_.Save({}, gone);
  for (const std::string& word : gone) words_.erase(word);
  for (const WordEntry& e : dropped) {
    if (on_change_) on_change_("dropped", e);
  }
  return dropped;
}

void Lexicon::MoveHolder(const std::string& from, const std::string& to) {
  std::vector<WordEntry> moved = Words(from);
  for (WordEntry& e : moved) e.holder = to;
  const std::lock_guard lock(mutex_);
  store_.Save(moved);
  for (const WordEntry& e : moved) {
    words_[e.word] = e;
    if (on_change_) on_change_("moved", e);
  }
}

}  // namespace gazed
