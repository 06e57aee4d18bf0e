// The dmsnav program: the only main() (STYLE 1).
#include <iostream>
#include <string>
#include <vector>

#include "cli.hpp"

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  return dmsnav::app::runCli(args, std::cout, std::cerr);
}
