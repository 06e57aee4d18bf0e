// libFuzzer target: a Nav2 parameter file's text through loadNavParamsString (nav/src/
// nav_params.cpp, param_section.cpp) over the embedded defaults, with the built-in layer plugins.
// Bad input must be an InputError; anything else (another exception, a crash, a sanitizer report)
// is a finding.

#include <cstddef>
#include <cstdint>
#include <string>

#include "dmsnav/core/error.hpp"
#include "dmsnav/nav/nav_params.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)dmsnav::nav::loadNavParamsString(text, "fuzz_params.yaml");
  } catch (const dmsnav::InputError&) {
  }
  return 0;
}
