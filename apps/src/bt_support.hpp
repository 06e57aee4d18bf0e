#pragma once
// Behavior-tree files for `validate` and the `bt` subcommand.

#include <filesystem>

namespace dmsnav::app {

/// Checks a tree file against BT.CPP's built-ins and the models of Nav2's nodes (and dmsnav's
/// implementations of them when the nav layer provides registerNavNodes). InputError with the
/// file and line on an unknown node or port.
void validateTreeFile(const std::filesystem::path& file);

}  // namespace dmsnav::app
