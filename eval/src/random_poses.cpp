#include "random_poses.hpp"

#include <cstdio>
#include <vector>

#include "dmsnav/core/error.hpp"
#include "dmsnav/core/random.hpp"
#include "dmsnav/sim/robot_presets.hpp"
#include "grid_queries.hpp"
#include "scenario_parts.hpp"

namespace dmsnav::eval {
namespace {

constexpr uint64_t kPoseStream = 0x706f736573ULL;  // "poses": independent of the sim's streams
constexpr int kStartAttempts = 64;

struct Sampler {
  const Scenario& scenario;
  GridView grid;
  Polygon footprint;
  std::vector<double> clearance;
  std::vector<uint8_t> candidate;  // far enough from anything blocked
  std::vector<uint8_t> passable;   // the robot's centre fits

  explicit Sampler(const Scenario& s)
      : scenario(s),
        grid(s.world.map, objectPolygons(s)),
        footprint(sim::robotFootprint(s.world.robot)),
        clearance(grid.clearance()),
        candidate(clearance.size(), 0),
        passable(clearance.size(), 0) {
    const double need = s.random_poses.clearance + 0.5 * grid.resolution();
    const double fit = passableClearance(s);
    for (std::size_t i = 0; i < clearance.size(); ++i) {
      candidate[i] = clearance[i] >= need ? 1 : 0;
      passable[i] = clearance[i] >= fit ? 1 : 0;
    }
  }

  static std::vector<Polygon> objectPolygons(const Scenario& s) {
    std::vector<Polygon> out;
    for (const auto& o : s.world.objects) out.push_back(objectPolygon(o));
    return out;
  }

  // Uniform over the cells accepted by `keep`, with a uniform heading; nothing if none is.
  template <typename Keep>
  std::optional<Pose2D> draw(Rng& rng, Keep keep) const {
    std::vector<std::size_t> cells;
    for (std::size_t i = 0; i < candidate.size(); ++i) {
      if (candidate[i] != 0 && keep(i)) cells.push_back(i);
    }
    if (cells.empty()) return std::nullopt;
    const Vec2 p = grid.cellCenter(grid.cellAt(cells[rng.index(cells.size())]));
    Pose2D pose{p.x, p.y, rng.uniform(-kPi, kPi)};
    if (!grid.footprintFree(footprint, pose)) return std::nullopt;
    return pose;
  }

  std::vector<uint8_t> reachableFrom(const Pose2D& pose) const {
    const auto cell = grid.worldToCell(pose.position());
    if (!cell) return std::vector<uint8_t>(passable.size(), 0);
    std::vector<uint8_t> from = passable;
    from[grid.index(*cell)] = 1;  // a fixed pose may sit closer to a wall than `fit`
    return reachableCells(grid, from, *cell);
  }

  Vec2 center(std::size_t i) const { return grid.cellCenter(grid.cellAt(i)); }
};

[[noreturn]] void noPose(const Scenario& s, const std::string& what) {
  char numbers[96];
  std::snprintf(numbers, sizeof numbers, " (clearance %g m, min_distance %g m)",
                s.random_poses.clearance, s.random_poses.min_distance);
  throw InputError(s.file.string(), s.random_poses.line, "random_poses",
                   "a map with room for " + what + numbers, "no free, reachable cell qualifies");
}

std::optional<Pose2D> drawGoal(const Sampler& sampler, Rng& rng, const Pose2D& start) {
  const auto reach = sampler.reachableFrom(start);
  const double min_distance = sampler.scenario.random_poses.min_distance;
  return sampler.draw(rng, [&](std::size_t i) {
    return reach[i] != 0 && distance(sampler.center(i), start.position()) >= min_distance;
  });
}

}  // namespace

double passableClearance(const Scenario& scenario) {
  // The box's own inscribed radius: a footprint mounted off the base (the Gazebo preset's, 6.4 cm
  // behind it) would otherwise read as a sliver from the base's point of view.
  const sim::RobotConfig& robot = scenario.world.robot;
  const Polygon box = rectangleFootprint(robot.footprint_length_x, robot.footprint_width_y);
  return inscribedRadius(box) + 0.5 * static_cast<double>(scenario.world.map.info.resolution);
}

EpisodePoses resolvePoses(const Scenario& scenario, uint64_t seed) {
  EpisodePoses out{scenario.start.pose,
                   scenario.goal ? std::optional<Pose2D>(scenario.goal->pose) : std::nullopt};
  const bool random_start = scenario.start.random;
  const bool random_goal = scenario.goal && scenario.goal->random;
  if (!random_start && !random_goal) return out;
  const Sampler sampler(scenario);
  Rng rng(deriveSeed(seed, kPoseStream));
  if (!random_start) {
    const auto goal = drawGoal(sampler, rng, out.start);
    if (!goal) noPose(scenario, "a random goal");
    out.goal = goal;
    return out;
  }
  for (int attempt = 0; attempt < kStartAttempts; ++attempt) {
    if (random_goal || !out.goal) {
      const auto start = sampler.draw(rng, [](std::size_t) { return true; });
      if (!start) continue;
      if (!random_goal) return {*start, out.goal};
      const auto goal = drawGoal(sampler, rng, *start);
      if (goal) return {*start, goal};
      continue;
    }
    // A random start for a fixed goal: reachable from the goal and far enough from it.
    const auto reach = sampler.reachableFrom(*out.goal);
    const Pose2D goal = *out.goal;
    const auto start = sampler.draw(rng, [&](std::size_t i) {
      return reach[i] != 0 &&
             distance(sampler.center(i), goal.position()) >= scenario.random_poses.min_distance;
    });
    if (start) return {*start, out.goal};
  }
  noPose(scenario, random_goal ? "a random start and goal" : "a random start");
}

}  // namespace dmsnav::eval
