// libFuzzer target: suite YAML through loadSuiteFile (eval/src/suite.cpp, vary.cpp), which reads
// a path: each input is written into a sandbox where `../scenarios/...` and the eval tests' suite
// scenarios resolve as they do for the files in suites/ and eval/test/data/suite/
// (fuzz_support.hpp), so those are seeds as they are. Bad input must be an InputError; anything
// else (another exception, a crash, a sanitizer report, a hang) is a finding.

#include <cstddef>
#include <cstdint>

#include "dmsnav/core/error.hpp"
#include "dmsnav/eval/suite.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const dmsnav::fuzz::Sandbox sandbox("suite");
  const auto file = sandbox.here() / "fuzz_suite.yaml";
  sandbox.scratch().write("a/b/c/d/fuzz_suite.yaml", data, size);
  try {
    (void)dmsnav::eval::loadSuiteFile(file);
  } catch (const dmsnav::InputError&) {
  }
  return 0;
}
