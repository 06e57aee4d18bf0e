#include "dmsnav/eval/runner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "dmsnav/core/error.hpp"
#include "random_poses.hpp"

namespace dmsnav::eval {
namespace {

namespace fs = std::filesystem;
const fs::path kData = DMSNAV_TEST_DATA_DIR;

// The 4 x 3 m test room: outer wall one cell (0.1 m) thick, an inner wall at x in [2.0, 2.2]
// from y = 0 up to y = 2.0.
Scenario room(const std::string& extra, const std::string& start = "[0.6, 0.6, 0.0]") {
  const std::string text =
      "name: room\nmap: room.yaml\nrobot: {preset: turtlebot3_waffle_pi, start: " + start + "}\n" +
      extra;
  return loadScenarioYaml(loadYamlString(text, (kData / "inline.yaml").string()),
                          kData / "inline.yaml");
}

bool expectation(const EpisodeResult& r, const std::string& key) {
  for (const auto& [name, held] : r.expectations) {
    if (name == key) return held;
  }
  ADD_FAILURE() << "no expectation " << key;
  return false;
}

bool hasEvent(const EpisodeResult& r, const std::string& type) {
  for (const auto& e : r.events) {
    if (e.type == type) return true;
  }
  return false;
}

TEST(Runner, NoneDrivesTheSegmentsOpenLoopAndStops) {
  const Scenario s = room("time_limit: 30\ndrive: [{until: 5.0, v: 0.2, w: 0.0}]\n");
  const EpisodeRun run = runEpisode(s, "none", 1);
  const EpisodeResult& r = run.result;
  EXPECT_EQ(r.outcome, Outcome::kSuccess);  // only no_collision expected, and it held
  EXPECT_NEAR(r.metrics.sim_time, 5.0, 1e-9) << "ends with the last segment";
  EXPECT_NEAR(r.metrics.path_length, 1.0, 0.05);
  EXPECT_EQ(r.metrics.collisions, 0);
  EXPECT_FALSE(r.metrics.time_to_goal.has_value());
  EXPECT_FALSE(r.metrics.min_pedestrian_distance.has_value()) << "no pedestrians";
  EXPECT_FALSE(run.replay.has_value());
  EXPECT_NE(r.trajectory_hash, 0U);
  EXPECT_GE(r.metrics.wall_time, 0.0);
}

TEST(Runner, OpenLoopReachesTheGoalWithinTolerance) {
  const Scenario s = room("goal: [1.6, 0.6, 0.0]\ndrive: [{until: 10.0, v: 0.25}]\n");
  const EpisodeResult r = runEpisode(s, "none", 1).result;
  EXPECT_EQ(r.outcome, Outcome::kSuccess);
  ASSERT_TRUE(r.metrics.time_to_goal.has_value());
  // 0.75 m at 0.25 m/s is 3 s; the episode ends 0.25 m early (goal tolerance).
  EXPECT_NEAR(*r.metrics.time_to_goal, 3.0, 0.2);
  EXPECT_TRUE(expectation(r, "reach_goal"));
  ASSERT_TRUE(r.metrics.shortest_path_length.has_value());
  EXPECT_NEAR(*r.metrics.shortest_path_length, 1.0, 0.02);
}

TEST(Runner, CollisionEndsTheEpisodeWhenAsked) {
  const Scenario s = room("drive: [{until: 20.0, v: 0.25}]\n", "[1.5, 1.0, 0.0]");
  const EpisodeResult r = runEpisode(s, "none", 3).result;  // straight into the inner wall
  EXPECT_EQ(r.outcome, Outcome::kCollision);
  EXPECT_GE(r.metrics.collisions, 1);
  EXPECT_LT(r.metrics.sim_time, 5.0);
  EXPECT_TRUE(hasEvent(r, "contact"));
}

TEST(Runner, CollisionWithoutEndOnCollisionRunsOnAndFailsNoCollision) {
  const Scenario s =
      room("end_on_collision: false\ndrive: [{until: 6.0, v: 0.25}]\n", "[1.5, 1.0, 0.0]");
  const EpisodeResult r = runEpisode(s, "none", 3).result;
  EXPECT_EQ(r.outcome, Outcome::kFailed);
  EXPECT_NEAR(r.metrics.sim_time, 6.0, 1e-9);
  EXPECT_FALSE(expectation(r, "no_collision"));
  EXPECT_LT(r.metrics.path_length, 0.6) << "the wall stops the robot";
}

TEST(Runner, TimeoutWhenTheGoalIsNotReached) {
  const Scenario s = room("goal: [3.4, 2.6, 0.0]\ntime_limit: 2.0\n");
  const EpisodeResult r = runEpisode(s, "none", 1).result;
  EXPECT_EQ(r.outcome, Outcome::kTimeout);
  EXPECT_NEAR(r.metrics.sim_time, 2.0, 1e-9);
  EXPECT_FALSE(r.metrics.time_to_goal.has_value());
  // Around the inner wall: up past y = 2.0 and down again, longer than the straight line.
  ASSERT_TRUE(r.metrics.shortest_path_length.has_value());
  EXPECT_GT(*r.metrics.shortest_path_length, distance({0.6, 0.6}, {3.4, 2.6}) + 0.1);
}

TEST(Runner, FaultIsLoggedAndAnUnrestartedSensorFailsItsExpectation) {
  const Scenario s = room(
      "time_limit: 3.0\nfaults:\n  - {target: lidar, at: {time: 1.0}, kind: dropout}\n"
      "expect: [restarted: lidar, no_collision]\n");
  const EpisodeResult r = runEpisode(s, "none", 1).result;
  EXPECT_TRUE(hasEvent(r, "fault"));
  EXPECT_FALSE(expectation(r, "restarted:lidar")) << "nobody restarts it under 'none'";
  EXPECT_TRUE(expectation(r, "no_collision"));
  EXPECT_EQ(r.outcome, Outcome::kFailed);
}

TEST(Runner, RandomPosesAreFreeFarApartAndSeeded) {
  const Scenario s =
      room("goal: random\nrandom_poses: {clearance: 0.3, min_distance: 2.0}\n", "random");
  const EpisodePoses a = resolvePoses(s, 11);
  const EpisodePoses b = resolvePoses(s, 11);
  EXPECT_EQ(a.start, b.start);
  ASSERT_TRUE(a.goal && b.goal);
  EXPECT_EQ(*a.goal, *b.goal);
  bool some_differ = false;
  for (uint64_t seed = 0; seed < 20; ++seed) {
    const EpisodePoses p = resolvePoses(s, seed);
    ASSERT_TRUE(p.goal.has_value());
    EXPECT_GE(distance(p.start.position(), p.goal->position()), 2.0);
    // clearance 0.3 m from the walls: inside [0.4, 3.6] x [0.4, 2.6] and off the inner wall.
    for (const Pose2D& q : {p.start, *p.goal}) {
      EXPECT_GE(q.x, 0.35);
      EXPECT_LE(q.x, 3.65);
      EXPECT_GE(q.y, 0.35);
      EXPECT_LE(q.y, 2.65);
      EXPECT_FALSE(q.x > 1.7 && q.x < 2.5 && q.y < 2.3) << q.x << " " << q.y;
    }
    some_differ = some_differ || !(p.start == a.start);
  }
  EXPECT_TRUE(some_differ);
}

TEST(Runner, ImpossibleRandomGoalIsInputError) {
  const Scenario s = room("goal: random\nrandom_poses: {min_distance: 50.0}\n");
  EXPECT_THROW(runEpisode(s, "none", 1), InputError);
}

TEST(Runner, UnknownSystemIsInputError) {
  const Scenario s = room("");
  try {
    runEpisode(s, "magic", 1);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "system");
    EXPECT_NE(std::string(e.what()).find("none"), std::string::npos);
  }
}

TEST(Runner, DebugCrashThrowsAtTheRequestedTime) {
  const Scenario s = room("debug: {crash_at: 0.5, crash: throw}\n");
  EXPECT_THROW(runEpisode(s, "none", 1), std::runtime_error);
}

TEST(Runner, DebugAbortKillsTheProcess) {
  const Scenario s = room("debug: {crash_at: 0.2, crash: abort}\n");
  EXPECT_DEATH(runEpisode(s, "none", 1), "");
}

TEST(Runner, StdNavigatesToTheGoalAndReportsItsRecoveries) {
  const Scenario s = loadScenarioFile(kData / "room_nav.yaml");
  RunOptions options;
  options.record_replay = true;
  const EpisodeRun run = runEpisode(s, "std", 3, options);
  const EpisodeResult& r = run.result;
  EXPECT_EQ(r.outcome, Outcome::kSuccess) << outcomeName(r.outcome);
  ASSERT_TRUE(r.metrics.time_to_goal.has_value());
  EXPECT_DOUBLE_EQ(*r.metrics.time_to_goal, r.metrics.sim_time);
  ASSERT_TRUE(r.metrics.final_goal_distance.has_value());
  EXPECT_LE(*r.metrics.final_goal_distance, 0.5);
  for (const char* key : {"spin", "backup", "wait", "clear_costmap"}) {
    EXPECT_EQ(r.metrics.recoveries.count(key), 1U) << key;
  }
  ASSERT_TRUE(r.metrics.min_pedestrian_distance.has_value());
  EXPECT_GT(*r.metrics.min_pedestrian_distance, 0.0);
  ASSERT_TRUE(run.replay.has_value());
  bool saw_plan = false;
  for (const ReplayFrame& f : run.replay->frames) saw_plan = saw_plan || !f.global_plan.empty();
  EXPECT_TRUE(saw_plan) << "the navigator's /plan is recorded";
  EXPECT_FALSE(run.replay->costmaps.empty()) << "costmap snapshots are recorded";
}

TEST(Runner, DmsRestartsADeadLidarAndTimesTheRecovery) {
  const Scenario s = room(
      "time_limit: 8.0\nfaults:\n  - {target: lidar, at: {time: 1.0}, kind: dropout}\n"
      "expect: [restarted: lidar, no_collision]\n");
  const EpisodeResult r = runEpisode(s, "dms", 1).result;
  EXPECT_EQ(r.outcome, Outcome::kSuccess) << outcomeName(r.outcome);
  EXPECT_TRUE(expectation(r, "restarted:lidar"));
  ASSERT_TRUE(r.metrics.fault_time.has_value());
  EXPECT_NEAR(*r.metrics.fault_time, 1.0, 0.011);
  ASSERT_TRUE(r.metrics.recovery_time.has_value());
  // Failed after 1.0 s of silence (SPEC 8), counted from the last scan (up to one 5 Hz scan period
  // before the fault), and restarted at once.
  EXPECT_GT(*r.metrics.recovery_time - *r.metrics.fault_time, 0.75);
  EXPECT_LT(*r.metrics.recovery_time - *r.metrics.fault_time, 2.5);
  EXPECT_GT(r.metrics.supervisor_events, 0);
  // std has nobody to restart the driver, and no tracker.
  const EpisodeResult baseline = runEpisode(s, "std", 1).result;
  EXPECT_EQ(baseline.outcome, Outcome::kFailed);
  EXPECT_FALSE(baseline.metrics.recovery_time.has_value());
  EXPECT_FALSE(baseline.metrics.moving_tracks.has_value());
}

TEST(Runner, DmsRefusesADetectorInputThatNamesNoLayer) {
  const fs::path params = fs::temp_directory_path() / "dmsnav_runner_dms_input.yaml";
  {
    std::ofstream out(params);
    out << "dynamic_obstacle_detector:\n  ros__parameters:\n"
           "    costmap_topic: /local_costmap/obstacle_layer/costmap\n";
  }
  Scenario s = loadScenarioFile(kData / "room_nav.yaml");
  s.params_file = params;
  try {
    runEpisode(s, "dms", 3);
    ADD_FAILURE() << "a detector reading nothing must not run";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "dynamic_obstacle_detector.costmap_topic");
  }
  fs::remove(params);
}

TEST(Runner, DmsNavigatesTheRoomAndTracksThePedestrian) {
  const Scenario s = loadScenarioFile(kData / "room_nav.yaml");
  const EpisodeResult r = runEpisode(s, "dms", 3).result;
  EXPECT_EQ(r.outcome, Outcome::kSuccess) << outcomeName(r.outcome);
  ASSERT_TRUE(r.metrics.moving_tracks.has_value()) << "the tracker published";
  EXPECT_LE(*r.metrics.moving_tracks, 3) << "one pedestrian, seen through a door at most";
}

/// room_nav with std, seed 3, the given localization, replay recorded.
EpisodeRun roomNavWithReplay(const std::string& localization) {
  Scenario s = loadScenarioFile(kData / "room_nav.yaml");
  s.localization = localization;
  RunOptions options;
  options.record_replay = true;
  return runEpisode(s, "std", 3, options);
}

TEST(Runner, ReplayRecordsTheAmclEstimateBesideTheTruth) {
  const EpisodeRun run = roomNavWithReplay("amcl");
  ASSERT_TRUE(run.replay.has_value());
  int with_estimate = 0;
  double worst = 0.0;
  for (const ReplayFrame& f : run.replay->frames) {
    // amcl publishes after its first scans (5 Hz): every frame from then on has an estimate.
    if (f.t >= 1.0) {
      EXPECT_TRUE(f.estimate.has_value()) << f.t;
    }
    if (!f.estimate) continue;
    ++with_estimate;
    worst = std::max(worst, distance(f.estimate->position(), f.robot.position()));
  }
  EXPECT_GT(with_estimate, 10);
  // The episode metric compares every /amcl_pose with the truth at its stamp.
  const EpisodeMetrics& m = run.result.metrics;
  ASSERT_TRUE(m.localization_error_mean && m.localization_error_max);
  EXPECT_GT(*m.localization_error_mean, 0.0);
  EXPECT_LE(*m.localization_error_mean, *m.localization_error_max);
  EXPECT_LT(*m.localization_error_max, 0.5);
  EXPECT_LT(worst, 0.5);
  EXPECT_GT(worst, 0.0) << "the estimate is AMCL's, not the truth copied";
}

TEST(Runner, OdometryLocalizationRecordsNoEstimate) {
  const EpisodeRun run = roomNavWithReplay("odometry");
  ASSERT_TRUE(run.replay.has_value());
  for (const ReplayFrame& f : run.replay->frames) EXPECT_FALSE(f.estimate.has_value());
  EXPECT_FALSE(run.result.metrics.localization_error_mean.has_value());
  EXPECT_FALSE(run.result.metrics.localization_error_max.has_value());
}

TEST(Runner, AmclKeepsTheStdRobotOnTheGoalWhereOdometryDrifts) {
  // A 15 m house pair (run 0 of the house_goals suite, 53-bit seeds): with odometry only, the
  // navigator "arrives" 0.63 m from the true goal (slip and yaw bias); AMCL corrects map -> odom
  // from the scans and the true pose ends within the goal checker's tolerance (0.23 m).
  Scenario s =
      loadScenarioFile(fs::path(DMSNAV_SOURCE_DIR) / "scenarios/house/goals_template.yaml");
  const uint64_t seed = 446255053293910ULL;  // episodeSeed(1, 0, 0, 0)
  s.localization = "amcl";
  const EpisodeResult amcl = runEpisode(s, "std", seed).result;
  s.localization = "odometry";
  const EpisodeResult odometry = runEpisode(s, "std", seed).result;
  EXPECT_EQ(amcl.outcome, Outcome::kSuccess) << outcomeName(amcl.outcome);
  ASSERT_TRUE(amcl.metrics.final_goal_distance && odometry.metrics.final_goal_distance);
  EXPECT_LT(*amcl.metrics.final_goal_distance, 0.35);
  EXPECT_GT(*odometry.metrics.final_goal_distance, 0.5);
  EXPECT_EQ(odometry.outcome, Outcome::kFailed) << "the navigator believed it had arrived";
}

TEST(Runner, ReplayRecordsFramesWithScanPointsInTheMapFrame) {
  const Scenario s = room("time_limit: 30\ndrive: [{until: 2.0, v: 0.2}]\n");
  RunOptions options;
  options.record_replay = true;
  options.replay_frame_period = 0.5;
  const EpisodeRun run = runEpisode(s, "none", 1, options);
  ASSERT_TRUE(run.replay.has_value());
  const ReplayData& replay = *run.replay;
  EXPECT_EQ(replay.frames.size(), 5U);  // t = 0, 0.5, 1.0, 1.5, 2.0
  EXPECT_EQ(replay.map.info.width, 40U);
  EXPECT_EQ(replay.footprint.size(), 4U);
  EXPECT_EQ(replay.result.scenario, "room");
  const ReplayFrame& last = replay.frames.back();
  EXPECT_NEAR(last.t, 2.0, 1e-9);
  EXPECT_GT(last.robot.x, 0.8);
  ASSERT_FALSE(last.scan_points.empty());
  // Every LIDAR hit lies on a wall of the room (within noise and a cell).
  for (const Vec2& p : last.scan_points) {
    const bool on_outer = p.x < 0.15 || p.x > 3.85 || p.y < 0.15 || p.y > 2.85;
    const bool on_inner = p.x > 1.95 && p.x < 2.25 && p.y < 2.05;
    EXPECT_TRUE(on_outer || on_inner) << p.x << ", " << p.y;
  }
}

}  // namespace
}  // namespace dmsnav::eval
