// libFuzzer target: .btlog bytes through readBtlog (bt/include/dmsnav/bt/file_logger2.hpp). The
// loader takes a path, so each input is written to this process's scratch folder. Bad input must
// be an InputError; anything else (another exception, a crash, a sanitizer report) is a finding.

#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "dmsnav/bt/file_logger2.hpp"
#include "dmsnav/core/error.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const dmsnav::fuzz::ScratchDir dir("btlog");
  const auto path = dir.write("input.btlog", data, size);
  try {
    const dmsnav::bt::BtlogContent content = dmsnav::bt::readBtlog(path);
    // A decoded log accounts for every byte: header, XML, start time, 9-byte records.
    const std::size_t decoded =
        18 + 1 + 4 + content.xml.size() + 8 + 9 * content.transitions.size();
    if (decoded != size) std::abort();
    for (const auto& t : content.transitions) {
      if (static_cast<int>(t.status) < 0 || static_cast<int>(t.status) > 4) std::abort();
    }
  } catch (const dmsnav::InputError&) {
  }
  return 0;
}
