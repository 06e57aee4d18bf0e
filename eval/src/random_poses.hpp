#pragma once
// SPEC 4 `random` start and goal poses, drawn from the episode seed. Private to eval.

#include <cstdint>
#include <optional>

#include "dmsnav/core/geometry.hpp"
#include "dmsnav/eval/scenario.hpp"

namespace dmsnav::eval {

struct EpisodePoses {
  Pose2D start{};
  std::optional<Pose2D> goal{};
};

/// Fixed poses pass through; random ones are drawn uniformly among free cells at least
/// `random_poses.clearance` from anything blocked (walls, unknown, objects), with the goal at
/// least `min_distance` from the start and reachable from it by the robot (8-connected cells
/// whose clearance fits the footprint's inscribed radius). The draw depends only on the scenario
/// and the seed, never on the system. InputError when no pose qualifies.
EpisodePoses resolvePoses(const Scenario& scenario, uint64_t seed);

/// The smallest clearance (m, between cell centres) at which the robot's centre may pass: the
/// inscribed radius plus half a cell for the blocked cell's own extent.
double passableClearance(const Scenario& scenario);

}  // namespace dmsnav::eval
