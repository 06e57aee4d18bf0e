#include "arguments.hpp"

#include <charconv>

#include "dmsnav/core/error.hpp"

namespace dmsnav::app {

Arguments::Arguments(std::string command, const std::vector<std::string>& args,
                     std::set<std::string> with_value, std::set<std::string> flags)
    : command_(std::move(command)) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.size() < 2 || a.compare(0, 2, "--") != 0) {
      positionals_.push_back(a);
    } else if (with_value.count(a) != 0) {
      if (i + 1 >= args.size()) fail(a, "a value after it", "nothing");
      values_.emplace_back(a, args[++i]);
    } else if (flags.count(a) != 0) {
      flags_seen_.insert(a);
    } else {
      std::string known;
      for (const auto& k : with_value) known += (known.empty() ? "" : ", ") + k;
      for (const auto& k : flags) known += (known.empty() ? "" : ", ") + k;
      fail(a, "a known option (" + known + ")", "unknown option '" + a + "'");
    }
  }
}

std::optional<std::string> Arguments::value(const std::string& name) const {
  std::optional<std::string> out;
  for (const auto& [key, v] : values_) {
    if (key == name) out = v;  // the last one wins, as with most command lines
  }
  return out;
}

std::optional<uint64_t> Arguments::unsignedValue(const std::string& name) const {
  const auto text = value(name);
  if (!text) return std::nullopt;
  // Every uint64 must pass: campaign seeds span the whole range (deriveSeed), and a result
  // line's seed is meant to be pasted back into `dmsnav run --seed`.
  uint64_t out = 0;
  const char* end = text->data() + text->size();
  const auto [ptr, ec] = std::from_chars(text->data(), end, out);
  if (text->empty() || ec != std::errc() || ptr != end) {
    fail(name, "a non-negative integer below 2^64", "'" + *text + "'");
  }
  return out;
}

void Arguments::fail(const std::string& field, const std::string& expected,
                     const std::string& found) const {
  throw InputError("dmsnav " + command_, 0, field, expected, found);
}

}  // namespace dmsnav::app
