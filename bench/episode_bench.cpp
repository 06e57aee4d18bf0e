// Whole-episode cost: one `std` episode of the thesis' Table 9 scenario (dynamic_world, three
// pedestrians) run end to end by the episode runner on one core, as a campaign worker runs it
// (simulator, nav stack with AMCL, observer; no replay). The counter is the real-time factor:
// simulated seconds per wall second (target: 300, issue "Navigation stack").

#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "dmsnav/eval/runner.hpp"
#include "dmsnav/eval/scenario.hpp"

namespace dmsnav::eval {
namespace {

void BM_StdEpisodeRealTimeFactor(benchmark::State& state, const char* file,
                                 const char* localization) {
  Scenario scenario = loadScenarioFile(std::filesystem::path(DMSNAV_SOURCE_DIR) / file);
  scenario.localization = localization;
  double simulated = 0.0;
  uint64_t seed = 1;
  for (auto _ : state) {
    const EpisodeRun run = runEpisode(scenario, "std", seed++);
    simulated += run.result.metrics.sim_time;
    benchmark::DoNotOptimize(run.result.outcome);
  }
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["sim_s_per_episode"] =
      benchmark::Counter(simulated, benchmark::Counter::kAvgIterations);
}

BENCHMARK_CAPTURE(BM_StdEpisodeRealTimeFactor, dynamic_world_0_5_amcl,
                  "scenarios/dynamic_world/peds_0.5.yaml", "amcl")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(20);
BENCHMARK_CAPTURE(BM_StdEpisodeRealTimeFactor, dynamic_world_0_5_odometry,
                  "scenarios/dynamic_world/peds_0.5.yaml", "odometry")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(20);

}  // namespace
}  // namespace dmsnav::eval

BENCHMARK_MAIN();
