#include "dmsnav/eval/episode.hpp"

#include <array>
#include <utility>

namespace dmsnav::eval {
namespace {

constexpr std::array<std::pair<Outcome, const char*>, 7> kOutcomeNames{{
    {Outcome::kSuccess, "success"},
    {Outcome::kCollision, "collision"},
    {Outcome::kTimeout, "timeout"},
    {Outcome::kAborted, "aborted"},
    {Outcome::kErrorState, "error_state"},
    {Outcome::kFailed, "failed"},
    {Outcome::kError, "error"},
}};

}  // namespace

const char* outcomeName(Outcome outcome) {
  for (const auto& [value, name] : kOutcomeNames) {
    if (value == outcome) return name;
  }
  return "error";
}

std::optional<Outcome> outcomeFromName(const std::string& name) {
  for (const auto& [value, spelled] : kOutcomeNames) {
    if (name == spelled) return value;
  }
  return std::nullopt;
}

}  // namespace dmsnav::eval
