// libFuzzer target: an ETH/UCY trajectory file (sim/src/trajectory_file.cpp) for pedestrian 1 at
// the SPEC's 2.5 Hz. The loader takes a path, so each input is written to this process's scratch
// folder. Bad input must be an InputError; anything else is a finding, and so is a result that is
// not strictly increasing in time or not finite.

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <vector>

#include "dmsnav/core/error.hpp"
#include "dmsnav/sim/simulation.hpp"
#include "fuzz_support.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const dmsnav::fuzz::ScratchDir dir("trajectory");
  const auto file = dir.write("trajectory.txt", data, size);
  try {
    const std::vector<dmsnav::sim::TrajectorySample> samples =
        dmsnav::sim::loadTrajectoryFile(file.string(), 1, 2.5);
    if (samples.empty()) std::abort();
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const auto& s = samples[i];
      if (!std::isfinite(s.t) || !std::isfinite(s.position.x) || !std::isfinite(s.position.y)) {
        std::abort();
      }
      if (i > 0 && !(samples[i - 1].t < s.t)) std::abort();
    }
  } catch (const dmsnav::InputError&) {
  }
  return 0;
}
