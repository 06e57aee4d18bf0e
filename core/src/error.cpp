#include "dmsnav/core/error.hpp"

namespace dmsnav {

std::string formatInputError(const std::string& file, int line, const std::string& field,
                             const std::string& expected, const std::string& found) {
  std::string out = file.empty() ? std::string("<input>") : file;
  if (line > 0) out += ":" + std::to_string(line);
  out += ": ";
  if (!field.empty()) out += field + ": ";
  out += "expected " + expected;
  if (!found.empty()) out += ", got " + found;
  return out;
}

InputError::InputError(std::string file, int line, std::string field, std::string expected,
                       std::string found)
    : std::runtime_error(formatInputError(file, line, field, expected, found)),
      file_(std::move(file)),
      line_(line),
      field_(std::move(field)),
      expected_(std::move(expected)),
      found_(std::move(found)) {}

InputError InputError::withFieldPrefix(const std::string& prefix) const {
  const std::string field = field_.empty() ? prefix : prefix + "." + field_;
  return InputError(file_, line_, field, expected_, found_);
}

void assertFailed(const char* condition, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: assertion failed: %s\n", file, line, condition);
  std::abort();
}

}  // namespace dmsnav
