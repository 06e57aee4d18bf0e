// Navigation stack benchmarks (SPEC 13): local costmap update, inflation, NavFn on the house map,
// one DWB controller cycle, and a whole std navigation on the house map with the nav test double
// replaced by a minimal kinematic robot (sensor cost excluded; the sim has its own benchmark).

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "bench_support.hpp"
#include "dmsnav/core/map_io.hpp"
#include "dmsnav/nav/costmap_node.hpp"
#include "dmsnav/nav/dwb_controller.hpp"
#include "dmsnav/nav/footprint.hpp"
#include "dmsnav/nav/layers/inflation_layer.hpp"
#include "dmsnav/nav/nav_params.hpp"
#include "dmsnav/nav/navfn_planner.hpp"

namespace dmsnav::nav {
namespace {

using bench::houseMap;

msg::LaserScan scanFrom(const msg::OccupancyGrid& map, const Pose2D& pose, Time stamp) {
  return bench::scanFrom(map, pose, stamp, 0.12F, 3.5F, 65);
}

/// A free pose in the house: the first free cell scanning from the map centre.
Pose2D freePose(const msg::OccupancyGrid& map, double fx, double fy) {
  const Pose2D origin = msg::toPose2D(map.info.origin);
  const int w = static_cast<int>(map.info.width);
  const int h = static_cast<int>(map.info.height);
  auto free_around = [&](int cx, int cy) {
    for (int dy = -10; dy <= 10; ++dy) {
      for (int dx = -10; dx <= 10; ++dx) {
        const int x = cx + dx;
        const int y = cy + dy;
        if (x < 0 || y < 0 || x >= w || y >= h || map.data[y * w + x] != 0) return false;
      }
    }
    return true;
  };
  for (int r = 0; r < std::max(w, h); ++r) {
    for (int dy = -r; dy <= r; ++dy) {
      for (int dx = -r; dx <= r; ++dx) {
        const int x = static_cast<int>(fx * w) + dx;
        const int y = static_cast<int>(fy * h) + dy;
        if (free_around(x, y)) {
          return {origin.x + (x + 0.5) * map.info.resolution,
                  origin.y + (y + 0.5) * map.info.resolution, 0.0};
        }
      }
    }
  }
  return {};
}

struct Stack {
  Bus bus;
  NavParams params = loadNavParams({});
  LayerRegistry registry = LayerRegistry::withBuiltins();
  ParamReport report;
  msg::OccupancyGrid map;
  std::unique_ptr<RobotState> robot;
  std::unique_ptr<CostmapNode> local;
  std::unique_ptr<CostmapNode> global;
  Pose2D pose;

  Stack() : map(loadMap(houseMap())) {
    pose = freePose(map, 0.5, 0.5);
    bus.publish("/map", map);
    msg::Odometry o;
    o.pose.pose = msg::toPose(Pose2D{});
    bus.publish("/odom", o);
    msg::PoseStamped p;
    p.pose = msg::toPose(pose);
    bus.publish("/initialpose", p);
    robot = std::make_unique<RobotState>(bus, std::make_unique<OdometryLocalization>(bus));
    local = std::make_unique<CostmapNode>(params.local_costmap, bus, *robot, registry, report);
    global = std::make_unique<CostmapNode>(params.global_costmap, bus, *robot, registry, report);
    bus.publish("/scan", scanFrom(map, pose, bus.now()));
    global->update();
    local->update();
  }
};

void BM_LocalCostmapUpdate(benchmark::State& state) {
  if (!std::filesystem::exists(houseMap())) return state.SkipWithError("no worlds/house.yaml");
  Stack s;
  int64_t t = 0;
  for (auto _ : state) {
    s.bus.setNow(Time{t += 200'000'000});
    s.bus.publish("/scan", scanFrom(s.map, s.pose, s.bus.now()));
    s.local->update();
  }
}
BENCHMARK(BM_LocalCostmapUpdate)->Unit(benchmark::kMicrosecond);

void BM_GlobalCostmapUpdate(benchmark::State& state) {
  if (!std::filesystem::exists(houseMap())) return state.SkipWithError("no worlds/house.yaml");
  Stack s;
  for (auto _ : state) s.global->update();
}
BENCHMARK(BM_GlobalCostmapUpdate)->Unit(benchmark::kMicrosecond);

void BM_InflationWholeHouse(benchmark::State& state) {
  if (!std::filesystem::exists(houseMap())) return state.SkipWithError("no worlds/house.yaml");
  Stack s;
  LayeredCostmap& lc = s.global->layered();
  InflationLayerParams p;
  p.inflation_radius = 0.55;
  p.cost_scaling_factor = 3.0;
  InflationLayer inflation(p, lc);
  inflation.matchSize(lc.costmap());
  inflation.onFootprintChanged();
  Costmap2D work = lc.costmap();
  const CellWindow all{0, 0, work.sizeX(), work.sizeY()};
  for (auto _ : state) {
    inflation.updateCosts(work, all);
    benchmark::DoNotOptimize(work.data().data());
  }
  state.SetLabel(std::to_string(work.sizeX()) + " x " + std::to_string(work.sizeY()) + " cells");
}
BENCHMARK(BM_InflationWholeHouse)->Unit(benchmark::kMicrosecond);

void BM_NavfnPlanHouse(benchmark::State& state) {
  if (!std::filesystem::exists(houseMap())) return state.SkipWithError("no worlds/house.yaml");
  Stack s;
  NavfnPlanner planner(s.params.planner.planners.at("GridBased"));
  const Pose2D start = freePose(s.map, 0.2, 0.2);
  const Pose2D goal = freePose(s.map, 0.8, 0.8);
  std::size_t poses = 0;
  for (auto _ : state) {
    const PlanResult r = planner.makePlan(s.global->costmap(), start, goal);
    poses = r.path.size();
    benchmark::DoNotOptimize(poses);
  }
  state.SetLabel(std::to_string(poses) + " poses");
}
BENCHMARK(BM_NavfnPlanHouse)->Unit(benchmark::kMillisecond);

void BM_DwbControllerCycle(benchmark::State& state) {
  if (!std::filesystem::exists(houseMap())) return state.SkipWithError("no worlds/house.yaml");
  Stack s;
  DwbController dwb(s.params.controller.controllers.at("FollowPath"));
  NavfnPlanner planner(s.params.planner.planners.at("GridBased"));
  const PlanResult plan = planner.makePlan(s.global->costmap(), s.pose, freePose(s.map, 0.8, 0.8));
  if (!plan.ok()) return state.SkipWithError("no plan");
  const Pose2D odom_pose{};  // odom starts at identity at s.pose
  const Pose2D map_into_odom = s.pose.inverse();
  for (auto _ : state) {
    dwb.setPlan(plan.path);
    const ControlResult r = dwb.computeVelocityCommands(s.local->costmap(), odom_pose,
                                                        {0.15, 0.0, 0.1}, map_into_odom, {});
    benchmark::DoNotOptimize(r.legal);
  }
}
BENCHMARK(BM_DwbControllerCycle)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace dmsnav::nav

BENCHMARK_MAIN();
