#include "dmsnav/nav/costmap_2d.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

#include "dmsnav/nav/layered_costmap.hpp"
#include "dmsnav/nav/layers/static_layer.hpp"
#include "support/costmap_fixture.hpp"
#include "support/unicycle_sim.hpp"

namespace dmsnav::nav {
namespace {

TEST(Costmap2D, WorldAndCellConversionsAreHalfOpen) {
  Costmap2D m(10, 10, 0.5, {1.0, 2.0}, 0);
  EXPECT_EQ(*m.worldToMap({1.0, 2.0}), (Cell{0, 0}));
  EXPECT_EQ(*m.worldToMap({1.49, 2.51}), (Cell{0, 1}));
  EXPECT_FALSE(m.worldToMap({0.99, 2.0}));
  EXPECT_FALSE(m.worldToMap({6.0, 2.0}));
  EXPECT_EQ(m.mapToWorld({0, 0}), (Vec2{1.25, 2.25}));
  EXPECT_EQ(m.worldToMapEnforceBounds({100.0, -100.0}), (Cell{9, 0}));
}

TEST(Costmap2D, UpdateOriginKeepsOverlappingCells) {
  Costmap2D m(10, 10, 1.0, {0.0, 0.0}, 0);
  m.setCost(5, 5, 200);
  m.updateOrigin({2.3, 1.0});
  EXPECT_EQ(m.origin(), (Vec2{2.0, 1.0}));
  EXPECT_EQ(m.cost(3, 4), 200);
  EXPECT_EQ(m.cost(9, 9), 0);
}

TEST(Costmap2D, MessageHasNav2Layout) {
  Costmap2D m(3, 2, 0.05, {1.0, 2.0}, msg::kNoInformation);
  const msg::Costmap c = m.toMsg(Time::fromSeconds(1.0), "map");
  EXPECT_EQ(c.metadata.width, 3u);
  EXPECT_EQ(c.metadata.height, 2u);
  EXPECT_EQ(c.data.size(), 6u);
  EXPECT_EQ(c.data[0], msg::kNoInformation);
  EXPECT_DOUBLE_EQ(c.metadata.origin.position.x, 1.0);
}

struct ShrinkingLayer : Layer {
  ShrinkingLayer() : Layer("shrinker") {}
  Bounds updateBounds(const Pose2D&, Bounds) override { return Bounds{}; }
  void updateCosts(Costmap2D&, const CellWindow&) override {}
};

TEST(LayeredCostmap, ALayerThatShrinksTheBoundsIsNamed) {
  LayeredCostmap lc(false, false);
  lc.resizeMap(10, 10, 0.1, {});
  lc.addLayer(std::make_unique<ShrinkingLayer>());
  try {
    lc.updateMap({});
    FAIL() << "expected an error";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("shrinker"), std::string::npos);
  }
}

TEST(StaticLayer, InterpretsOccupancyLikeNav2AndSizesTheMaster) {
  test::CostmapFixture f(false, true);
  msg::OccupancyGrid g = test::makeGrid(2.0, 1.0, 0.1, {});
  g.data[25] = -1;
  g.data[26] = 50;
  f.bus.publish("/map", g);
  LayerConfig c;
  c.name = "static_layer";
  c.plugin = "nav2_costmap_2d::StaticLayer";
  auto layer = std::make_unique<StaticLayer>(c, f.context(Frame::kMap), f.report);
  EXPECT_EQ(layer->interpretValue(100), msg::kLethalObstacle);
  EXPECT_EQ(layer->interpretValue(-1), msg::kNoInformation);
  EXPECT_EQ(layer->interpretValue(50), msg::kFreeSpace);  // trinary
  f.costmap.addLayer(std::move(layer));
  f.setPose({1.0, 0.5, 0.0});
  f.costmap.updateMap({1.0, 0.5, 0.0});
  const Costmap2D& m = f.costmap.costmap();
  EXPECT_EQ(m.sizeX(), 20);
  EXPECT_EQ(m.sizeY(), 10);
  EXPECT_EQ(m.cost(0, 0), msg::kLethalObstacle);
  EXPECT_EQ(m.cost(5, 1), msg::kNoInformation);
  EXPECT_EQ(m.cost(6, 1), msg::kFreeSpace);
}

}  // namespace
}  // namespace dmsnav::nav
