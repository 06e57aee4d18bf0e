#pragma once
/// dwb_critics::BaseObstacleCritic: the cost of the cell under each pose; a lethal, inscribed or
/// unknown cell, or a pose off the grid, makes the trajectory illegal. The score is the last
/// pose's cost (or the sum with sum_scores).

#include "dmsnav/nav/critics/trajectory_critic.hpp"

namespace dmsnav::nav {

class BaseObstacleCritic : public TrajectoryCritic {
 public:
  explicit BaseObstacleCritic(const CriticParams& params)
      : TrajectoryCritic(params), sum_scores_(params.sum_scores) {}
  bool prepare(const CriticData& data) override {
    costmap_ = data.costmap;
    return true;
  }
  std::optional<double> score(const Trajectory2D& trajectory) override;

 private:
  const Costmap2D* costmap_{nullptr};
  bool sum_scores_{false};
};

}  // namespace dmsnav::nav
