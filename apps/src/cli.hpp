#pragma once
// The dmsnav command line (SPEC 11): `run`, `validate`, `bt`, `eval`, `merge`, `--help`.
// Exit codes: 0 ran (whatever the outcomes), 2 bad input ("error: <message>" on stderr, the
// message naming file, line or field), 1 internal error. Kept in a library so tests call it.

#include <ostream>
#include <string>
#include <vector>

namespace dmsnav::app {

/// `args` are the words after the program name.
int runCli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

int runRunCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int runValidateCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);
int runBtSubcommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err);

/// The help text of the whole program.
std::string usageText();

inline constexpr int kExitOk = 0;
inline constexpr int kExitInternal = 1;
inline constexpr int kExitBadInput = 2;

}  // namespace dmsnav::app
