#pragma once

#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "service/behaviour/word_store.h"

namespace gazed {

/// A naming that cannot be taken as asked; `code` says why, `holder` what holds the word.
class NamingError : public std::runtime_error {
 public:
  enum class Code { kInvalid, kConflict, kUnknownWord };
  NamingError(Code code, const std::string& message, std::string holder = {})
      : std::runtime_error(message), code_(code), holder_(std::move(holder)) {}
  Code code() const { return code_; }
  const std::string& holder() const { return holder_; }

 private:
  Code code_;
  std::string holder_;
};

/// How a word heard for a thing is taken.
enum class NamingMode {
  kHear,     ///< one more naming (thesis 10.2); a word another thing holds is a conflict
  kMove,     ///< the word leaves what holds it; this is its first naming of the new thing
  kCorrect,  ///< "no, this is the X": the word leaves what holds it and is firm at once
};

/// What a naming did.
struct Naming {
  WordEntry entry;             ///< the word as it now is
  std::string change;          ///< "associated", "confirmed", "made firm", "moved", "corrected"
  std::string previous_holder;  ///< what held it before a move or correction, else ""
};

/// The robot's words for things (thesis 10.2): a word heard while the robot fixates an
/// object, and not heard for another, is associated with it; three consistent namings
/// make it firm. Mutual exclusivity is a bias, not a law: a second word for a thing that
/// already has a firm one is taken, but needs kExclusivityExtra more namings to be firm.
/// A holder is an object ("objects/<n>", so the name covers every view of it) or the
/// person. Every change is written through to the WordStore before it is seen; one that
/// cannot be written is not made. Thread-safe.
class Lexicon {
 public:
  static constexpr int kFirmNamings = 3;
  static constexpr int kExclusivityExtra = 2;
  static constexpr size_t kMaxWordBytes = 40;

  /// A change made: its name (Naming::change, or "forgotten", "dropped" with its object,
  /// "moved" with its views) and the word as it is now (as it was, if it is gone).
  using OnChange = std::function<void(const std::string& change, const WordEntry& word)>;

  /// Loads the words kept in `store`, which must outlive it; `on_change` is told of each
  /// change, under the lexicon's lock (it must not call back). @throws PokeStoreError.
  explicit Lexicon(WordStore& store, OnChange on_change = {});

  /// `word` as kept: trimmed, ASCII lower case, runs of spaces as one. @throws
  /// NamingError(kInvalid) for an empty word, one over kMaxWordBytes, or one with other
  /// than letters, digits, spaces, '-' and '\''.
  static std::string Normalise(const std::string& word);

  /// Hears `word` for `holder`. @throws NamingError (kInvalid; kConflict for kHear of a
  /// word another holder has, naming it) and PokeStoreError; then nothing changed.
  Naming Name(const std::string& word, const std::string& holder, NamingMode mode);
  /// Forgets `word`; returns it as it was. @throws NamingError(kInvalid, kUnknownWord), PokeStoreError.
  WordEntry Forget(const std::string& word);
  /// The word, if it names anything. @throws NamingError(kInvalid).
  std::optional<WordEntry> Find(const std::string& word) const;
  /// The words for `holder` ("" for all), by word.
  std::vector<WordEntry> Words(const std::string& holder = "") const;

  /// `holder` is gone (a forgotten object): its words are dropped; returns them.
  /// @throws PokeStoreError.
  std::vector<WordEntry> DropHolder(const std::string& holder);
  /// `from`'s views are `to`'s now (re-clustering retired `from`): its words move, keeping
  /// their namings. @throws PokeStoreError.
  void MoveHolder(const std::string& from, const std::string& to);

 private:
  /// Namings `holder` needs for a new word: more if it has a firm one.
  int NeededFor(const std::string& holder) const;

  WordStore& store_;
  OnChange on_change_;
  mutable std::mutex mutex_;
  std::map<std::string, WordEntry> words_;
};

}  // namespace gazed
