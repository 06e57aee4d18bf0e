#pragma once
/// Output paths checked before any work (`run --out/--replay`, `eval --out`, `merge --out`): a run
/// of an hour must not end in "cannot write". Each check creates what the command would create
/// anyway (the folder, a file's parent folders) and proves it writable with a probe file it removes
/// again; a failure is InputError naming the path, the option and the reason.

#include <filesystem>
#include <string>

namespace dmsnav {

/// `dir` exists or is created, is a folder, and a file can be written in it.
void requireWritableFolder(const std::filesystem::path& dir, const std::string& option);

/// `file` can be written: its parent folder exists or is created and is writable, and `file` is
/// not a folder. Nothing is written at `file` itself.
void requireWritableFile(const std::filesystem::path& file, const std::string& option);

}  // namespace dmsnav
