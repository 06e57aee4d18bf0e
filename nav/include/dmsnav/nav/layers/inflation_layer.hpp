#pragma once
/// nav2_costmap_2d::InflationLayer: every lethal cell spreads cost to the cells within
/// inflation_radius, cost(d) = 253 inside the inscribed radius and
/// 252 * exp(-cost_scaling_factor * (d - inscribed_radius)) beyond it (d in metres, from the
/// nearest lethal cell found by brushfire order, as Nav2). The cost kernel is cached per
/// resolution / radius and recomputed only when they change.

#include <cstdint>
#include <vector>

#include "dmsnav/nav/layer.hpp"

namespace dmsnav::nav {

struct InflationLayerParams {
  bool enabled{true};
  double inflation_radius{0.55};     ///< m
  double cost_scaling_factor{10.0};  ///< 1/m (Nav2's code default; the params file sets 3.0)
  bool inflate_unknown{false};
  bool inflate_around_unknown{false};
};

class InflationLayer : public Layer {
 public:
  InflationLayer(const LayerConfig& config, const LayerContext& context, ParamReport& report);
  /// For tests and benchmarks: an inflation layer over `costmap` with explicit parameters.
  InflationLayer(const InflationLayerParams& params, LayeredCostmap& costmap);
  Bounds updateBounds(const Pose2D& robot, Bounds so_far) override;
  void updateCosts(Costmap2D& master, const CellWindow& window) override;
  void matchSize(const Costmap2D& master) override;
  void reset() override { need_reinflation_ = true; }
  void onFootprintChanged() override;
  /// The cost at `distance_cells` from an obstacle (Nav2's computeCost).
  uint8_t computeCost(double distance_cells) const;
  const InflationLayerParams& params() const { return params_; }

 private:
  void computeCaches();
  InflationLayerParams params_;
  LayeredCostmap* costmap_{nullptr};
  double resolution_{0.0};
  double inscribed_radius_{0.0};
  int cell_inflation_radius_{0};
  std::vector<uint8_t> cached_costs_;  ///< by (dx, dy), (r+2)^2 entries
  std::vector<double> cached_distances_;
  std::vector<uint8_t> seen_;
  struct QueuedCell {
    int x{0};
    int y{0};
    int src_x{0};
    int src_y{0};
  };
  std::vector<std::vector<QueuedCell>> bins_;  ///< by squared cell distance
  Bounds last_{};
  bool need_reinflation_{true};
};

}  // namespace dmsnav::nav
