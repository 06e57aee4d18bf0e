#pragma once
/// Error tiers (STYLE 7): DMSNAV_ASSERT for programmer errors, InputError for bad input at the
/// edge (a loader, a parser, the bus entry), std::optional for an expected miss.

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace dmsnav {

/// Bad input: names the source file, the line (0 when unknown), the field, what was expected and
/// what was found. Only apps/ turns it into a message and exit code 2.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, int line, std::string field, std::string expected,
             std::string found = {});

  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& field() const { return field_; }
  const std::string& expected() const { return expected_; }
  const std::string& found() const { return found_; }

  /// A copy with `prefix.` put before the field, to add context as the error propagates.
  InputError withFieldPrefix(const std::string& prefix) const;

 private:
  std::string file_;
  int line_;
  std::string field_;
  std::string expected_;
  std::string found_;
};

/// Formats `file:line: field: expected E, got F` (parts that are empty are left out).
std::string formatInputError(const std::string& file, int line, const std::string& field,
                             const std::string& expected, const std::string& found);

[[noreturn]] void assertFailed(const char* condition, const char* file, int line);

}  // namespace dmsnav

/// Programmer error: prints the condition with file:line and aborts (Box2D's B2_ASSERT).
#define DMSNAV_ASSERT(cond)                                         \
  do {                                                              \
    if (!(cond)) ::dmsnav::assertFailed(#cond, __FILE__, __LINE__); \
  } while (false)
