#include "dmsnav/nav/layers/inflation_layer.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "dmsnav/nav/footprint.hpp"
#include "dmsnav/nav/layered_costmap.hpp"

namespace dmsnav::nav {
namespace {

struct Inflated {
  LayeredCostmap lc{false, false};
  std::unique_ptr<InflationLayer> layer;
  explicit Inflated(double radius = 0.55, double scaling = 3.0) {
    lc.resizeMap(100, 100, 0.05, {0.0, 0.0});
    lc.setFootprint(footprintFromRadius(0.22));
    InflationLayerParams p;
    p.inflation_radius = radius;
    p.cost_scaling_factor = scaling;
    layer = std::make_unique<InflationLayer>(p, lc);
    layer->matchSize(lc.costmap());
  }
  void inflate() { layer->updateCosts(lc.costmap(), {0, 0, 100, 100}); }
};

TEST(InflationLayer, CostFallsWithDistanceFromObstacle) {
  Inflated f;
  f.lc.costmap().setCost(50, 50, msg::kLethalObstacle);
  f.inflate();
  const auto& m = f.lc.costmap();
  EXPECT_EQ(m.cost(50, 50), msg::kLethalObstacle);
  int previous = 255;
  for (int d = 1; d <= 11; ++d) {
    const int c = m.cost(50 + d, 50);
    EXPECT_LE(c, previous) << "d = " << d;
    previous = c;
  }
  EXPECT_EQ(m.cost(50 + 13, 50), 0);  // beyond the 0.55 m radius
}

TEST(InflationLayer, InscribedCellsAre253AndOutsideFollowsNav2Formula) {
  Inflated f;
  f.lc.costmap().setCost(50, 50, msg::kLethalObstacle);
  f.inflate();
  const auto& m = f.lc.costmap();
  const double inscribed = f.lc.inscribedRadius();
  for (int d = 1; d <= 11; ++d) {
    const double dist = d * 0.05;
    const int expected =
        dist <= inscribed ? 253 : static_cast<int>(252.0 * std::exp(-3.0 * (dist - inscribed)));
    EXPECT_EQ(m.cost(50 + d, 50), expected) << "d = " << d;
  }
}

TEST(InflationLayer, NearestObstacleWins) {
  Inflated f;
  f.lc.costmap().setCost(40, 50, msg::kLethalObstacle);
  f.lc.costmap().setCost(60, 50, msg::kLethalObstacle);
  f.inflate();
  const auto& m = f.lc.costmap();
  EXPECT_EQ(m.cost(45, 50), m.cost(55, 50));
  EXPECT_EQ(m.cost(45, 50), f.layer->computeCost(5.0));
}

TEST(InflationLayer, DoesNotOverwriteUnknownWithLowCosts) {
  Inflated f;
  f.lc.costmap().setCost(50, 50, msg::kLethalObstacle);
  f.lc.costmap().setCost(58, 50, msg::kNoInformation);
  f.lc.costmap().setCost(52, 50, msg::kNoInformation);
  f.inflate();
  EXPECT_EQ(f.lc.costmap().cost(58, 50), msg::kNoInformation);
  EXPECT_EQ(f.lc.costmap().cost(52, 50), msg::kInscribedInflatedObstacle);
}

TEST(InflationLayer, OnlyWritesInsideTheWindow) {
  Inflated f;
  f.lc.costmap().setCost(50, 50, msg::kLethalObstacle);
  f.layer->updateCosts(f.lc.costmap(), {52, 0, 100, 100});
  EXPECT_EQ(f.lc.costmap().cost(49, 50), 0);
  EXPECT_GT(f.lc.costmap().cost(53, 50), 0);
}

TEST(InflationLayer, BoundsGrowByTheInflationRadius) {
  Inflated f;
  f.layer->updateBounds({}, {});  // first call inflates everything
  Bounds b;
  b.touch(1.0, 1.0);
  const Bounds out = f.layer->updateBounds({}, b);
  EXPECT_TRUE(out.contains(b));
  EXPECT_DOUBLE_EQ(out.min_x, 1.0 - 0.55);
  EXPECT_DOUBLE_EQ(out.max_y, 1.0 + 0.55);
}

}  // namespace
}  // namespace dmsnav::nav
