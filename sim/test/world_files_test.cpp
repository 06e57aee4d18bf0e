// The shipped worlds (SPEC 3): dynamic_world's arena and the house's rooms, doors and clutter.
#include <gtest/gtest.h>

#include <deque>
#include <string>

#include "dmsnav/core/map_io.hpp"
#include "world.hpp"

namespace dmsnav::sim {
namespace {

msg::OccupancyGrid world(const std::string& name) {
  return loadMap(std::string(DMSNAV_SOURCE_DIR) + "/worlds/" + name + ".yaml");
}

bool solidAt(const msg::OccupancyGrid& m, Vec2 p) {
  const int x = static_cast<int>(std::floor((p.x - m.info.origin.position.x) / m.info.resolution));
  const int y = static_cast<int>(std::floor((p.y - m.info.origin.position.y) / m.info.resolution));
  return m.data[static_cast<std::size_t>(y) * m.info.width + static_cast<std::size_t>(x)] > 50;
}

TEST(Worlds, DynamicWorldIsAClosed10By5Arena) {
  const msg::OccupancyGrid m = world("dynamic_world");
  EXPECT_FLOAT_EQ(m.info.resolution, 0.05F);
  for (double x = 0.025; x < 10.0; x += 0.05) {
    EXPECT_FALSE(solidAt(m, {x, 0.025}));
    EXPECT_FALSE(solidAt(m, {x, 4.975}));
    EXPECT_TRUE(solidAt(m, {x, -0.025}));
    EXPECT_TRUE(solidAt(m, {x, 5.025}));
  }
  for (double y = 0.025; y < 5.0; y += 0.05) {
    EXPECT_TRUE(solidAt(m, {-0.025, y}));
    EXPECT_TRUE(solidAt(m, {10.025, y}));
  }
  int solid = 0;
  for (int8_t v : m.data) solid += v > 50 ? 1 : 0;
  EXPECT_EQ(solid, 206 * 106 - 200 * 100);  // nothing inside but walls around
}

/// Cells a disc robot of `radius` can centre on, reachable from `from` (4-connected flood).
int reachable(const msg::OccupancyGrid& m, Vec2 from, double radius, std::vector<Vec2> targets,
              int& targets_reached) {
  const int w = static_cast<int>(m.info.width), h = static_cast<int>(m.info.height);
  const int r = static_cast<int>(std::ceil(radius / m.info.resolution));
  std::vector<char> blocked(m.data.size(), 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      if (m.data[static_cast<std::size_t>(y * w + x)] <= 50) continue;
      for (int dy = -r; dy <= r; ++dy) {
        for (int dx = -r; dx <= r; ++dx) {
          const int nx = x + dx, ny = y + dy;
          if (dx * dx + dy * dy <= r * r && nx >= 0 && ny >= 0 && nx < w && ny < h) {
            blocked[static_cast<std::size_t>(ny * w + nx)] = 1;
          }
        }
      }
    }
  }
  const auto cell = [&](Vec2 p) {
    return static_cast<int>((p.y - m.info.origin.position.y) / m.info.resolution) * w +
           static_cast<int>((p.x - m.info.origin.position.x) / m.info.resolution);
  };
  std::vector<char> seen(m.data.size(), 0);
  std::deque<int> queue{cell(from)};
  seen[static_cast<std::size_t>(cell(from))] = 1;
  int count = 0;
  while (!queue.empty()) {
    const int c = queue.front();
    queue.pop_front();
    ++count;
    for (int n : {c - 1, c + 1, c - w, c + w}) {
      if (n < 0 || n >= w * h || seen[static_cast<std::size_t>(n)] ||
          blocked[static_cast<std::size_t>(n)]) {
        continue;
      }
      seen[static_cast<std::size_t>(n)] = 1;
      queue.push_back(n);
    }
  }
  targets_reached = 0;
  for (Vec2 t : targets) targets_reached += seen[static_cast<std::size_t>(cell(t))] ? 1 : 0;
  return count;
}

TEST(Worlds, HouseRoomsAreFurnishedAndJoinedByPassableDoors) {
  const msg::OccupancyGrid m = world("house");
  const double width = m.info.width * m.info.resolution, height = m.info.height * m.info.resolution;
  EXPECT_NEAR(width, 15.3, 0.01);
  EXPECT_NEAR(height, 10.3, 0.01);
  // Every room centre is reachable from the corridor by a disc of the robot's half width plus
  // a margin (0.31 m wide robot through 1.0 m doors: centre clearance 0.5 m).
  const std::vector<Vec2> rooms = {{3.0, 7.5}, {8.5, 8.0}, {12.0, 7.0},
                                   {2.0, 2.5}, {6.5, 2.5}, {12.0, 2.5}};
  int reached = 0;
  reachable(m, {7.5, 5.0}, 0.35, rooms, reached);
  EXPECT_EQ(reached, 6);
  // ... but a 1.2 m disc cannot leave the corridor: the rooms are joined by doors, not open.
  reachable(m, {7.5, 5.0}, 0.6, rooms, reached);
  EXPECT_EQ(reached, 0);
  // Furnished: well over the walls alone (outer + inner walls are about 3,300 cells).
  int solid = 0;
  for (int8_t v : m.data) solid += v > 50 ? 1 : 0;
  EXPECT_GT(solid, 6000);
}

}  // namespace
}  // namespace dmsnav::sim
