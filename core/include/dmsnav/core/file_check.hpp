#pragma once
/// What is wrong with a path that should be a readable regular file, in words for an InputError's
/// "got": a missing file, a folder, a device and a dangling link are different mistakes.

#include <filesystem>
#include <optional>
#include <string>

namespace dmsnav {

/// Nothing when `file` is a regular file (after links); otherwise "no such file", "a folder",
/// "a device or other special file (...)" or "a symbolic link to nothing".
std::optional<std::string> regularFileProblem(const std::filesystem::path& file);

}  // namespace dmsnav
