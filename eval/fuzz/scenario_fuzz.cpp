// libFuzzer target: scenario YAML text through the scenario loader (eval/src/scenario.cpp), as
// loadScenarioFile reads a file. The document is taken to lie in a sandbox where the repository's
// worlds, scenarios, params and trees are where real scenarios' relative paths look for them
// (fuzz_support.hpp), so the files in scenarios/ are seeds as they are. Bad input must be an
// InputError; anything else (another exception, a crash, a sanitizer report, a hang) is a finding.

#include <cstddef>
#include <cstdint>
#include <string>

#include "dmsnav/core/error.hpp"
#include "dmsnav/core/yaml.hpp"
#include "dmsnav/eval/scenario.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const dmsnav::fuzz::Sandbox sandbox("scenario");
  const std::string text(reinterpret_cast<const char*>(data), size);
  const auto file = sandbox.here() / "fuzz.yaml";
  try {
    const dmsnav::YamlNode root = dmsnav::loadYamlString(text, file.string());
    (void)dmsnav::eval::loadScenarioYaml(root, file);
  } catch (const dmsnav::InputError&) {
  }
  return 0;
}
