// AMCL benchmarks (SPEC 13): one filter update (motion model, likelihood field over 60 beams,
// KLD resampling, clustering) on the house map with a fixed particle count, and building the
// likelihood field from the map. Run: build/<dir>/bench/amcl_bench

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "bench_support.hpp"
#include "dmsnav/core/map_io.hpp"
#include "dmsnav/nav/amcl.hpp"

namespace dmsnav::nav {
namespace {

using bench::houseMap;

msg::LaserScan scanFrom(const msg::OccupancyGrid& map, const Pose2D& pose, Time stamp) {
  return bench::scanFrom(map, pose, stamp, 0.2F, 8.0F, 100);
}

/// One AMCL update per iteration: the robot turns 0.25 rad back and forth in place (more than
/// update_min_a), so every scan triggers motion, sensor and resampling steps.
void BM_AmclUpdate(benchmark::State& state) {
  if (!std::filesystem::exists(houseMap())) return state.SkipWithError("no worlds/house.yaml");
  const auto particles = static_cast<int>(state.range(0));
  Bus bus;
  const msg::OccupancyGrid map = loadMap(houseMap());
  bus.publish("/map", map);
  const Pose2D start{10.725, 5.225, 1.990438};  // a free pose (the house start of the lead's runs)
  const Pose2D turned{start.x, start.y, start.theta + 0.25};
  msg::PoseStamped initial;
  initial.header.frame_id = "map";
  initial.pose = msg::toPose(start);
  bus.publish("/initialpose", initial);
  AmclParams params;
  params.min_particles = params.max_particles = particles;  // fixed count: KLD cannot shrink it
  AmclLocalization amcl(params, bus, 1);
  const msg::LaserScan scans[2] = {scanFrom(map, start, {}), scanFrom(map, turned, {})};
  int64_t t = 0;
  int k = 0;
  for (auto _ : state) {
    t += 200'000'000;
    msg::Odometry odom;
    odom.header.stamp = Time{t};
    odom.pose.pose = msg::toPose(k % 2 == 0 ? Pose2D{0.0, 0.0, 0.0} : Pose2D{0.0, 0.0, 0.25});
    amcl.onOdometry(odom);
    msg::LaserScan scan = scans[k % 2];
    scan.header.stamp = Time{t};
    bus.publish("/scan", scan);
    ++k;
  }
  if (amcl.updateCount() < k) state.SkipWithError("a scan did not update the filter");
  state.counters["particles"] = static_cast<double>(amcl.particleCount());
}
BENCHMARK(BM_AmclUpdate)->Arg(500)->Arg(2000)->Unit(benchmark::kMillisecond);

/// Building the likelihood field (distance transform of the occupied cells) for the house map,
/// which AMCL does once per received map.
void BM_AmclMapSetup(benchmark::State& state) {
  if (!std::filesystem::exists(houseMap())) return state.SkipWithError("no worlds/house.yaml");
  Bus bus;
  bus.publish("/map", loadMap(houseMap()));
  for (auto _ : state) {
    AmclLocalization amcl(AmclParams{}, bus, 1);
    benchmark::DoNotOptimize(amcl.hasMap());
  }
}
BENCHMARK(BM_AmclMapSetup)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace dmsnav::nav

BENCHMARK_MAIN();
