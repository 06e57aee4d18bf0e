// The simulator alone (SPEC 13): dynamic_world with three pedestrians and every sensor, driven
// open loop, reported as simulated seconds per wall second on one core; and the cost of one
// 360-beam LIDAR scan.
//
//   build/<dir>/bench/sim_bench
#include <benchmark/benchmark.h>

#include <string>

#include "dmsnav/core/bus.hpp"
#include "dmsnav/core/executor.hpp"
#include "dmsnav/core/map_io.hpp"
#include "dmsnav/sim/ray_caster.hpp"
#include "dmsnav/sim/simulation.hpp"

namespace {

using namespace dmsnav;

sim::WorldConfig dynamicWorld(const std::string& world = "dynamic_world") {
  sim::WorldConfig c;
  c.map = loadMap(std::string(DMSNAV_SOURCE_DIR) + "/worlds/" + world + ".yaml");
  c.robot.start = {1.0, 2.5, 0.0};
  for (double x : {3.0, 5.0, 7.0}) {
    sim::PedestrianConfig p;
    p.waypoints = {{x, 0.5}, {x, 4.5}};
    p.speed = 1.0;
    p.phase.reset();
    c.pedestrians.push_back(p);
  }
  c.seed = 7;
  return c;
}

/// A 20 Hz controller stand-in: back and forth along the arena's long axis through the
/// pedestrians' lanes, 4 m each way at 0.2 m/s.
class OpenLoop : public Component {
 public:
  explicit OpenLoop(Bus& bus) : bus_(bus) {}
  std::string_view name() const override { return "open_loop"; }
  Duration period() const override { return Duration::fromMilliseconds(50); }
  void tick(Time now) override {
    msg::Twist t;
    t.linear.x = (static_cast<int64_t>(now.seconds()) % 40 < 20) ? 0.2 : -0.2;
    bus_.publish("/cmd_vel", t);
  }

 private:
  Bus& bus_;
};

void BM_SimulatorRealTimeFactor(benchmark::State& state) {
  const sim::WorldConfig config = dynamicWorld();
  const double episode_s = 60.0;
  double simulated = 0.0;
  for (auto _ : state) {
    state.PauseTiming();
    Bus bus;
    Executor executor(bus);
    auto simulation = std::make_unique<sim::Simulation>(config, bus, executor);
    OpenLoop drive(bus);
    executor.add(drive, -200);
    state.ResumeTiming();
    executor.runUntil(Time::fromSeconds(episode_s));
    benchmark::DoNotOptimize(simulation->trajectoryHash());
    simulated += episode_s;
  }
  // Rate counters divide by the wall time of the timed region: simulated s per wall s.
  state.counters["sim_s_per_wall_s"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimulatorRealTimeFactor)->Unit(benchmark::kMillisecond);

void BM_LidarScan360(benchmark::State& state, const char* world) {
  const sim::WorldConfig config = dynamicWorld(world);
  const sim::RayCaster caster(sim::wallSegments(config.map), 360);
  const std::vector<sim::Disc> pedestrians = {
      {{3.0, 1.5}, 0.15}, {{5.0, 3.0}, 0.15}, {{7.0, 2.0}, 0.15}};
  std::vector<double> ranges;
  double yaw = 0.0;
  for (auto _ : state) {
    caster.cast({1.2, 2.4}, yaw, 8.0, {}, pedestrians, ranges);
    benchmark::DoNotOptimize(ranges.data());
    yaw += 0.01;
  }
  state.counters["beams"] = 360;
}
// The whole LIDAR driver tick (ray cast, noise, message, publish) inside the simulator: the
// LIDAR runs at 1 kHz and every other sensor almost never, so one simulated second is 1,000 scans
// plus 100 physics steps (about 2 % of the time, see BM_SimulatorRealTimeFactor).
void BM_LidarDriverScan(benchmark::State& state) {
  sim::WorldConfig config = dynamicWorld();
  config.lidar.rate_hz = 1000.0;
  config.imu.rate_hz = config.odom.rate_hz = config.bumper.rate_hz = config.battery.rate_hz = 1e-3;
  Bus bus;
  Executor executor(bus);
  sim::Simulation simulation(config, bus, executor);
  double t = 0.0;
  for (auto _ : state) {
    t += 1.0;
    executor.runUntil(Time::fromSeconds(t));
  }
  state.SetItemsProcessed(state.iterations() * 1000);  // items/s = scans per CPU second
}
BENCHMARK(BM_LidarDriverScan)->Unit(benchmark::kMillisecond);

BENCHMARK_CAPTURE(BM_LidarScan360, dynamic_world, "dynamic_world")->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_LidarScan360, house, "house")->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
