// The time-aware controller's search (issue 15): clearance against predicted people, waiting
// only outside lanes, the static world, its parameters.
#include "dmsnav/predictive/time_aware_controller.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "dmsnav/core/error.hpp"
#include "dmsnav/nav/controller_registry.hpp"
#include "dmsnav/nav/nav_params.hpp"

namespace dmsnav::predictive {
namespace {

TimeAwareParams testParams() {
  TimeAwareParams p;
  p.robot_radius = 0.21;
  return p;
}

/// A free 10 x 10 m grid around the origin.
nav::Costmap2D freeGrid() { return nav::Costmap2D(200, 200, 0.05, {-5.0, -5.0}, 0); }

std::vector<Pose2D> straightPath(double length) {
  std::vector<Pose2D> out;
  for (double x = 0.0; x <= length + 1e-9; x += 0.05) out.push_back({x, 0.0, 0.0});
  return out;
}

/// A person walking at `speed` along +y on x = `x`, at y = y0 now.
Prediction crossing(double x, double y0, double speed, double radius = 0.15) {
  AgentState a;
  a.id = 1;
  a.position = {x, y0};
  a.velocity = {0.0, speed};
  a.radius = radius;
  a.position_covariance = {0.0025, 0.0, 0.0025};
  a.velocity_covariance = {0.01, 0.0, 0.01};
  PredictorParams pp;
  MotionPredictor predictor(pp, nullptr);
  return predictor.predict(a);
}

/// The smallest clearance (centre distance minus both radii) of the planned profile.
double minClearance(const PlanSnapshot& s, const TimeAwareParams& p) {
  double best = 1e9;
  for (std::size_t k = 0; k < s.profile.size(); ++k) {
    for (const Prediction& person : s.predictions) {
      const PredictedState st = person.at(static_cast<double>(k) * p.time_step);
      best = std::min(best, distance(s.profile[k], st.mean) - p.robot_radius - person.agent.radius);
    }
  }
  return best;
}

TEST(TimeAwareController, DrivesAtFullSpeedOnAnEmptyPath) {
  TimeAwareController c(testParams(), nullptr, nullptr);
  const PlanSnapshot s = c.plan(freeGrid(), {0, 0, 0}, 0.26, straightPath(4.0), {}, Time{});
  ASSERT_TRUE(s.feasible);
  ASSERT_FALSE(s.speeds.empty());
  EXPECT_DOUBLE_EQ(s.speeds.front(), 0.26);
  EXPECT_DOUBLE_EQ(s.offset, 0.0);
}

TEST(TimeAwareController, KeepsClearanceFromAPersonCrossingAhead) {
  const TimeAwareParams p = testParams();
  // Crossing 1 m ahead at 1 m/s, arriving on the path when the robot would be there.
  for (double y0 : {-4.0, -3.5, -3.0, -2.5, -2.0, -1.5}) {
    TimeAwareController c(p, nullptr, nullptr);
    const PlanSnapshot s =
        c.plan(freeGrid(), {0, 0, 0}, 0.26, straightPath(4.0), {crossing(1.0, y0, 1.0)}, Time{});
    ASSERT_TRUE(s.feasible) << "y0 " << y0;
    EXPECT_GE(minClearance(s, p), p.safety_margin - 1e-6) << "y0 " << y0;
    EXPECT_DOUBLE_EQ(s.lane_wait, 0.0) << "y0 " << y0;
  }
}

TEST(TimeAwareController, WaitsBeforeTheLaneNotInIt) {
  const TimeAwareParams p = testParams();
  // A file of people 1.5 m apart walking across x = 0.8: the lane is swept all the time, so the
  // robot cannot cross within the horizon; it must hold before the lane.
  TimeAwareController c(p, nullptr, nullptr);
  std::vector<Prediction> people;
  for (double y0 = -9.0; y0 <= 1.5; y0 += 1.5) people.push_back(crossing(0.8, y0, 1.0));
  const PlanSnapshot s = c.plan(freeGrid(), {0, 0, 0}, 0.0, straightPath(4.0), people, Time{});
  ASSERT_FALSE(s.profile.empty());
  EXPECT_DOUBLE_EQ(s.lane_wait, 0.0);
  EXPECT_GE(minClearance(s, p), p.safety_margin - 1e-6);
  // It stops short of the lane: the lane starts 0.8 - 0.15 - 0.21 - 0.1 - uncertainty ahead.
  EXPECT_LT(s.profile.back().x, 0.8 - 0.15 - 0.21 - 0.1 + 1e-6);
}

TEST(TimeAwareController, BacksOutOfALaneThatAPersonWillSweep) {
  // The robot stands with its front in a lane that a file of people sweeps without a gap
  // (1.5 m apart at 1 m/s on x = 0.35): forwards it cannot cross, standing it is walked into
  // (the next person is 2 s away); only backing out of the lane keeps the clearance.
  TimeAwareParams p = testParams();
  p.lateral_offsets = {0.0};
  std::vector<Prediction> people;
  for (double y0 = -12.5; y0 <= -2.0; y0 += 1.5) people.push_back(crossing(0.35, y0, 1.0));
  TimeAwareController c(p, nullptr, nullptr);
  const PlanSnapshot s = c.plan(freeGrid(), {0, 0, 0}, 0.0, straightPath(4.0), people, Time{});
  ASSERT_FALSE(s.speeds.empty());
  EXPECT_LT(s.speeds.front(), 0.0);
  EXPECT_GE(s.speeds.front(), -p.reverse_levels * p.max_vel_x / p.speed_levels - 1e-9);
  EXPECT_GE(minClearance(s, p), p.safety_margin - 1e-6);

  // Without reverse the least bad profile comes within the person's radius + margin.
  p.reverse_levels = 0;
  TimeAwareController forward_only(p, nullptr, nullptr);
  const PlanSnapshot f =
      forward_only.plan(freeGrid(), {0, 0, 0}, 0.0, straightPath(4.0), people, Time{});
  EXPECT_FALSE(f.feasible);
  EXPECT_LT(minClearance(f, p), p.safety_margin);
}

TEST(TimeAwareController, GrazesAPersonsUncertaintyBandRatherThanMeetTheirDisc) {
  // Every profile meets the uncertainty band of people who pass 0.6 m ahead (0.39 m from the
  // robot's disc, inside their 0.2 m + 0.3 m of margin and uncertainty): standing
  // at the lane's edge only grazes it (a soft conflict), driving on meets their disc.
  TimeAwareParams p = testParams();
  p.lateral_offsets = {0.0};
  p.reverse_levels = 0;
  p.max_uncertainty = 0.3;
  std::vector<Prediction> people;
  for (double y0 = -12.5; y0 <= -1.0; y0 += 1.5) people.push_back(crossing(0.6, y0, 1.0));
  TimeAwareController c(p, nullptr, nullptr);
  const PlanSnapshot s = c.plan(freeGrid(), {0, 0, 0}, 0.0, straightPath(4.0), people, Time{});
  ASSERT_FALSE(s.profile.empty());
  EXPECT_FALSE(s.feasible);
  EXPECT_GE(minClearance(s, p), p.safety_margin - 1e-6);
}

TEST(TurnBackHypotheses, ASlowingTrackIsAlsoPredictedWalkingBack) {
  TurnBackHypotheses h(0.6, 3.0, 0.5);
  msg::ObstacleArray tracks;
  msg::Obstacle o;
  o.id = "a";
  o.velocity = {0.0, 1.0, 0.0};
  tracks.obstacles = {o};
  // Walking at 1 m/s for 4 s (longer than the memory: the peak is held while near it).
  for (int i = 0; i <= 20; ++i) {
    tracks.header.stamp = Time::fromSeconds(0.2 * i);
    EXPECT_EQ(h.update(tracks).size(), 1U);
  }
  // Slowing at the lane's end: a reversed copy at the peak speed.
  tracks.obstacles[0].velocity = {0.0, 0.25, 0.0};
  tracks.header.stamp = Time::fromSeconds(4.2);
  const std::vector<msg::Obstacle> out = h.update(tracks);
  ASSERT_EQ(out.size(), 2U);
  EXPECT_DOUBLE_EQ(out[0].velocity.y, 0.25);
  EXPECT_NEAR(out[1].velocity.y, -1.0, 1e-9);
  // A track that was never fast, or one that is gone, has none.
  TurnBackHypotheses slow(0.6, 3.0, 0.5);
  msg::ObstacleArray walker;
  walker.obstacles = {o};
  walker.obstacles[0].velocity = {0.0, 0.3, 0.0};
  EXPECT_EQ(slow.update(walker).size(), 1U);
  walker.obstacles[0].velocity = {0.0, 0.1, 0.0};
  EXPECT_EQ(slow.update(walker).size(), 1U);
  tracks.obstacles.clear();
  EXPECT_TRUE(h.update(tracks).empty());
}

TEST(TimeAwareController, StopsBeforeALethalCellOnThePath) {
  TimeAwareParams p = testParams();
  p.lateral_offsets = {0.0};
  nav::Costmap2D grid = freeGrid();
  const auto cell = grid.worldToMap({1.0, 0.0});
  ASSERT_TRUE(cell);
  grid.setCost(cell->x, cell->y, msg::kLethalObstacle);
  TimeAwareController c(p, nullptr, nullptr);
  const PlanSnapshot s = c.plan(grid, {0, 0, 0}, 0.26, straightPath(4.0), {}, Time{});
  ASSERT_FALSE(s.profile.empty());
  for (Vec2 q : s.profile) EXPECT_LT(q.x, 1.0 - 0.04);
}

TEST(TimeAwareController, TakesAnOffsetAroundAStaticObstacle) {
  TimeAwareParams p = testParams();
  nav::Costmap2D grid = freeGrid();
  const auto cell = grid.worldToMap({1.0, 0.0});
  grid.setCost(cell->x, cell->y, msg::kLethalObstacle);
  TimeAwareController c(p, nullptr, nullptr);
  const PlanSnapshot s = c.plan(grid, {0, 0, 0}, 0.26, straightPath(4.0), {}, Time{});
  EXPECT_NE(s.offset, 0.0);
  EXPECT_GT(s.profile.back().x, 1.0);
}

TEST(TimeAwareController, RespectsTheAccelerationLimitOfItsProfile) {
  TimeAwareParams p = testParams();
  p.acc_lim_x = 0.3;  // 0.06 m/s per 0.2 s step: one level of 0.065 at most... at least one level
  TimeAwareController c(p, nullptr, nullptr);
  const PlanSnapshot s = c.plan(freeGrid(), {0, 0, 0}, 0.0, straightPath(4.0), {}, Time{});
  ASSERT_GE(s.speeds.size(), 4U);
  EXPECT_NEAR(s.speeds[0], 0.065, 1e-9);
  EXPECT_NEAR(s.speeds[1], 0.13, 1e-9);
}

TEST(TimeAwareController, ReadsItsSectionStrictly) {
  const std::string text = R"(controller_server:
  ros__parameters:
    FollowPath:
      plugin: "dmsnav_predictive::TimeAwareController"
      horizon: 8.0
      lateral_offsets: [0.0, 0.3, -0.3]
)";
  nav::ControllerRegistry registry = nav::ControllerRegistry::withBuiltins();
  registerTimeAwareController(registry);
  nav::NavParamsOptions options;
  options.controller_registry = &registry;
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "dmsnav_tac_params_test.yaml";
  { std::ofstream(file) << text; }
  const nav::NavParams params = nav::loadNavParams(file, options);
  const nav::ControllerConfig& config = params.controller.controller_configs.at("FollowPath");
  EXPECT_EQ(config.plugin, kTimeAwareControllerPlugin);
  nav::ParamReport report;
  const TimeAwareParams read = readTimeAwareParams(config, report);
  EXPECT_DOUBLE_EQ(read.horizon, 8.0);
  EXPECT_EQ(read.lateral_offsets, (std::vector<double>{0.0, 0.3, -0.3}));
  { std::ofstream(file) << text << "      horizen: 8.0\n"; }
  EXPECT_THROW(nav::loadNavParams(file, options), InputError);  // a misspelt key
  // A file written for DWB: its own keys are reported as not used, its speed cap is honoured.
  { std::ofstream(file) << text << "      sim_time: 1.7\n      max_speed_xy: 0.2\n"; }
  const nav::NavParams dwb_keys = nav::loadNavParams(file, options);
  nav::ParamReport dwb_report;
  const TimeAwareParams capped =
      readTimeAwareParams(dwb_keys.controller.controller_configs.at("FollowPath"), dwb_report);
  EXPECT_DOUBLE_EQ(capped.max_vel_x, 0.2);
  EXPECT_NE(std::find(dwb_report.unsupported.begin(), dwb_report.unsupported.end(),
                      "controller_server.FollowPath.sim_time"),
            dwb_report.unsupported.end());
  // A search table of gigabytes is refused, not allocated.
  { std::ofstream(file) << text << "      time_step: 0.02\n      speed_levels: 50\n"; }
  EXPECT_THROW(nav::loadNavParams(file, options), InputError);
  { std::ofstream(file) << text; }
  EXPECT_THROW(nav::loadNavParams(file), InputError);  // not registered: unknown plugin
  std::filesystem::remove(file);
}

}  // namespace
}  // namespace dmsnav::predictive
