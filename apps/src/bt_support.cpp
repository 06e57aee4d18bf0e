#include "bt_support.hpp"

#include "cli.hpp"
#include "dmsnav/bt/factory.hpp"

#if __has_include("dmsnav/bt/cli.hpp")
#include "dmsnav/bt/cli.hpp"
#define DMSNAV_HAVE_BT_CLI 1
#endif

namespace dmsnav::app {

void validateTreeFile(const std::filesystem::path& file) {
  bt::BtFactory factory;
  bt::registerNav2NodeModels(factory);
  factory.validateFile(file);
}

int runBtSubcommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
#ifdef DMSNAV_HAVE_BT_CLI
  return bt::runBtCommand(args, out, err);
#else
  (void)args;
  (void)out;
  err << "error: 'dmsnav bt' is not available yet in this build\n";
  return kExitInternal;
#endif
}

}  // namespace dmsnav::app
