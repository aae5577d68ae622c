#include "service/behaviour/poke_record.h"

#include <array>
#include <cctype>

namespace gazed {
namespace {

constexpr std::array<const char*, 5> kActions = {"side-tap", "back-slap", "pull-in", "push-away", "watch"};
constexpr std::array<const char*, 8> kStages = {"fixating", "reaching", "watching", "contact",
                                                "segmenting", "done", "failed", "cancelled"};

}  // namespace

const char* PokeActionName(PokeAction action) { return kActions[static_cast<size_t>(action)]; }
const char* PokeStageName(PokeStage stage) { return kStages[static_cast<size_t>(stage)]; }

std::optional<PokeAction> ParsePokeAction(const std::string& name) {
  for (size_t i = 0; i < kActions.size(); ++i) {
    if (name == kActions[i]) return static_cast<PokeAction>(i);
  }
  return std::nullopt;
}

std::optional<PokeStage> ParsePokeStage(const std::string& name) {
  for (size_t i = 0; i < kStages.size(); ++i) {
    if (name == kStages[i]) return static_cast<PokeStage>(i);
  }
  return std::nullopt;
}

std::optional<uint64_t> ParsePokeId(const std::string& id) {
  constexpr std::string_view kPrefix = "pokes/";
  if (id.size() <= kPrefix.size() || id.size() > kPrefix.size() + 18 || id.compare(0, kPrefix.size(), kPrefix) != 0) {
    return std::nullopt;
  }
  uint64_t number = 0;
  for (size_t i = kPrefix.size(); i < id.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(id[i]))) return std::nullopt;
    number = number * 10 + static_cast<uint64_t>(id[i] - '0');
  }
  if (number == 0) return std::nullopt;
  return number;
}

}  // namespace gazed
