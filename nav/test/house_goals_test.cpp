// Seeded random start/goal pairs in the house map with the std stack and the kinematic test
// double: success, time to goal and path length over the shortest path are printed. Six pairs by
// default (a test must stay quick); DMSNAV_NAV_HOUSE_PAIRS=50 runs the full figure and
// DMSNAV_NAV_PARAMS=<file> lays a parameter file over the defaults for experiments. The test
// asserts what the baseline must never do (touch a wall); the success rate is a measured figure
// of the Nav2-equivalent baseline, reported in docs/nav.md, not a tuning target.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <queue>

#include "dmsnav/core/map_io.hpp"
#include "dmsnav/core/random.hpp"
#include "dmsnav/nav/nav_stack.hpp"
#include "support/unicycle_sim.hpp"

namespace dmsnav::nav {
namespace {

struct Grid {
  msg::OccupancyGrid map;
  std::vector<double> clearance;  ///< m to the nearest non-free cell
  int w{0};
  int h{0};
  double res{0.05};
  Vec2 origin{};

  explicit Grid(msg::OccupancyGrid m) : map(std::move(m)) {
    w = static_cast<int>(map.info.width);
    h = static_cast<int>(map.info.height);
    res = map.info.resolution;
    origin = msg::toPose2D(map.info.origin).position();
    // Brushfire (8-connected, Euclidean to the source) distance to non-free cells.
    clearance.assign(static_cast<std::size_t>(w) * h, 1e9);
    using Item = std::tuple<double, int, int, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    for (int i = 0; i < w * h; ++i) {
      if (map.data[i] != 0) open.push({0.0, i, i % w, i / w});
    }
    while (!open.empty()) {
      // Not a structured binding: clang 14 cannot capture one in the lambda below.
      const auto [d, i, source_x, source_y] = open.top();
      const int sx = source_x;
      const int sy = source_y;
      open.pop();
      if (d >= clearance[i]) continue;
      clearance[i] = d;
      forEachNeighbour(i, [&](int n, int, int) {
        const double nd = std::hypot(n % w - sx, n / w - sy) * res;
        if (nd < clearance[n]) open.push({nd, n, sx, sy});
      });
    }
  }
  /// Calls f(n, dx, dy) for each of the up to eight grid neighbours n of cell i.
  template <typename F>
  void forEachNeighbour(int i, F&& f) const {
    const int x = i % w;
    const int y = i / w;
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dx = -1; dx <= 1; ++dx) {
        const int nx = x + dx;
        const int ny = y + dy;
        if ((dx == 0 && dy == 0) || nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        f(ny * w + nx, dx, dy);
      }
    }
  }
  Vec2 centre(int i) const {
    return {origin.x + (i % w + 0.5) * res, origin.y + (i / w + 0.5) * res};
  }
  /// 8-connected shortest path length through cells with clearance >= `radius`, or < 0.
  double shortest(int from, int to, double radius) const {
    std::vector<double> dist(clearance.size(), 1e18);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    dist[from] = 0.0;
    open.push({0.0, from});
    while (!open.empty()) {
      // Not a structured binding: clang 14 cannot capture one in the lambda below.
      const double d = open.top().first;
      const int i = open.top().second;
      open.pop();
      if (d > dist[i]) continue;
      if (i == to) return d;
      forEachNeighbour(i, [&](int n, int dx, int dy) {
        if (clearance[n] < radius) return;
        const double nd = d + std::hypot(dx, dy) * res;
        if (nd < dist[n]) {
          dist[n] = nd;
          open.push({nd, n});
        }
      });
    }
    return -1.0;
  }
};

TEST(HouseGoals, StdReachesSeededRandomGoals) {
  const auto file = std::filesystem::path(DMSNAV_SOURCE_DIR) / "worlds/house.yaml";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no " << file;
  const Grid grid(loadMap(file));
  int pairs = 6;
  if (const char* env = std::getenv("DMSNAV_NAV_HOUSE_PAIRS")) pairs = std::atoi(env);
  std::vector<int> candidates;
  for (int i = 0; i < grid.w * grid.h; ++i) {
    if (grid.map.data[i] == 0 && grid.clearance[i] >= 0.4) candidates.push_back(i);
  }
  ASSERT_FALSE(candidates.empty());
  int successes = 0;
  int collisions = 0;
  double total_time = 0.0;
  double total_ratio = 0.0;
  for (int k = 0; k < pairs; ++k) {
    Rng rng(1000 + static_cast<uint64_t>(k));
    int from = 0;
    int to = 0;
    double shortest = -1.0;
    while (shortest < 0.0) {
      from = candidates[rng.index(candidates.size())];
      to = candidates[rng.index(candidates.size())];
      if (distance(grid.centre(from), grid.centre(to)) < 2.0) continue;
      shortest = grid.shortest(from, to, 0.22);
    }
    const Pose2D start{grid.centre(from).x, grid.centre(from).y, rng.uniform(-kPi, kPi)};
    const Pose2D goal{grid.centre(to).x, grid.centre(to).y, rng.uniform(-kPi, kPi)};
    Bus bus;
    Executor executor(bus);
    test::UnicycleSimOptions so;
    so.start = start;
    so.radius = 0.2;
    test::UnicycleSim sim(bus, grid.map, so);
    executor.add(sim, 0);
    sim.publishStart();
    NavStackOptions options;
    // A diagnostic overlay (e.g. a critic list) for experiments; unset in CI.
    if (const char* params = std::getenv("DMSNAV_NAV_PARAMS")) options.params_file = params;
    NavStack stack(options, bus, executor);
    executor.runFor(Duration::fromMilliseconds(100));
    stack.navigateToPose(goal);
    const Time t0 = bus.now();
    while (stack.status() == NavStatus::kRunning && (bus.now() - t0).seconds() < 180.0) {
      executor.runFor(Duration::fromMilliseconds(100));
    }
    const bool ok = stack.status() == NavStatus::kSucceeded && sim.contactTicks() == 0;
    if (sim.contactTicks() > 0) ++collisions;
    if (ok) {
      ++successes;
      total_time += (bus.now() - t0).seconds();
      total_ratio += sim.pathLength() / shortest;
    }
    std::printf(
        "pair %d: (%.2f, %.2f) -> (%.2f, %.2f) %s in %.1f s, path %.2f m, shortest %.2f m%s\n", k,
        start.x, start.y, goal.x, goal.y, ok ? "reached" : "FAILED", (bus.now() - t0).seconds(),
        sim.pathLength(), shortest, ok ? "" : (" (" + stack.abortReason() + ")").c_str());
  }
  std::printf(
      "house goals: %d / %d reached, %d with contact, mean time %.1f s, mean path / "
      "shortest %.3f\n",
      successes, pairs, collisions, successes ? total_time / successes : 0.0,
      successes ? total_ratio / successes : 0.0);
  EXPECT_EQ(collisions, 0);
  EXPECT_GT(successes, 0);
}

}  // namespace
}  // namespace dmsnav::nav
