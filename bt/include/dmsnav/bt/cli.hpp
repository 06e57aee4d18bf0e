#pragma once
/// The `dmsnav bt ...` subcommands, as a function: apps/ owns main() and passes a factory on
/// which every layer registered its nodes (SPEC 11).

#include <ostream>
#include <string>
#include <vector>

#include "dmsnav/bt/factory.hpp"

namespace dmsnav::bt {

/// `args` are the words after `dmsnav bt`:
///   models [--all]     print the TreeNodesModel of every registered node (--all: built-ins too)
///   validate FILE...   load each file against the registered models
///   print FILE         an indented outline of every tree in the file
/// Returns 0 on success, 2 on bad input or usage (the message names file and line, on `err`).
int runBtCommand(const std::vector<std::string>& args, BtFactory& factory, std::ostream& out,
                 std::ostream& err);

}  // namespace dmsnav::bt
