#pragma once
// The true static world: walls from the occupancy grid (with a distance field for cheap
// clearance bounds) and the objects the robot's map does not contain.

#include <cstdint>
#include <vector>

#include "box.hpp"
#include "dmsnav/core/messages.hpp"
#include "dmsnav/sim/simulation.hpp"
#include "dmsnav/sim/world_config.hpp"

namespace dmsnav::sim {

/// How far something is, and what it is.
struct Proximity {
  double distance{std::numeric_limits<double>::infinity()};
  ContactKind kind{ContactKind::kNone};
};

class World {
 public:
  World(const msg::OccupancyGrid& map, const std::vector<ObjectConfig>& objects);

  /// Distance from `box` to the nearest wall cell or object. Exact when below `care` (m);
  /// otherwise a lower bound on it that is >= care (cheap: from the distance field).
  Proximity staticProximity(const Box& box, double care) const;
  /// Distance (m) from `p` to the nearest wall surface, approximate to a cell, and the unit
  /// direction pointing away from it; for the social force.
  double wallDistance(Vec2 p, Vec2& away) const;
  /// Nearest point of any object to `p` (p itself when inside one); false when there is none.
  bool nearestObjectPoint(Vec2 p, Vec2& nearest) const;
  /// True when `p` lies in a wall cell or inside an object.
  bool isBlocked(Vec2 p) const;

  const msg::OccupancyGrid& map() const { return map_; }
  const std::vector<ObjectConfig>& objects() const { return objects_; }

 private:
  bool cellOf(Vec2 p, int& x, int& y) const;
  bool solid(int x, int y) const {
    return solid_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                  static_cast<std::size_t>(x)] != 0;
  }
  double fieldAt(int x, int y) const {
    return field_[static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) +
                  static_cast<std::size_t>(x)];
  }
  double wallProximity(const Box& box, double care) const;
  double objectDistance(std::size_t i, const Box& box) const;
  void buildDistanceField();

  msg::OccupancyGrid map_;
  int width_{0};
  int height_{0};
  double resolution_{0.05};
  Vec2 origin_{};
  std::vector<uint8_t> solid_;
  std::vector<float> field_;  ///< m, cell centre to the nearest solid cell centre
  std::vector<ObjectConfig> objects_;
  std::vector<Box> object_boxes_;  ///< box objects as boxes; discs as their bounding squares
};

}  // namespace dmsnav::sim
