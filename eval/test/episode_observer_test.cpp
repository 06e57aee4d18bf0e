#include "episode_observer.hpp"

#include <gtest/gtest.h>

#include <map>

#include "dmsnav/core/executor.hpp"
#include "dmsnav/eval/scenario.hpp"
#include "dmsnav/sim/simulation.hpp"

namespace dmsnav::eval {
namespace {

const std::filesystem::path kData = DMSNAV_TEST_DATA_DIR;

TEST(EpisodeObserver, ScoresEachEstimateAgainstTheTruthAtItsStamp) {
  // The robot drives straight at 0.25 m/s; every 0.2 s an "estimate" of where it was 30 ms
  // earlier, 0.1 m off sideways, arrives. Compared with the truth at its stamp the error is
  // exactly 0.1 m; compared with the truth on arrival it would be about 0.1004 m.
  const Scenario scenario = loadScenarioFile(kData / "room_nav.yaml");
  sim::WorldConfig world = scenario.world;
  world.robot.start = {0.6, 0.6, 0.0};
  world.pedestrians.clear();
  Bus bus;
  Executor executor(bus);
  sim::Simulation sim(world, bus, executor);
  EpisodeObserver observer(bus, sim, std::nullopt);
  EXPECT_FALSE(observer.localizationError().has_value());
  msg::Twist cmd;
  cmd.linear.x = 0.25;
  std::map<int64_t, Vec2> truth_at;  // ns -> true position after that step
  const Duration step = Duration::fromMilliseconds(10);
  Time now{};
  for (int i = 1; i <= 300; ++i) {
    bus.publish("/cmd_vel", cmd);
    now = now + step;
    executor.runUntil(now);
    truth_at[now.ns] = sim.truth().pose.position();
    if (i % 20 == 0) {
      const Time stamp = now - Duration::fromMilliseconds(30);
      msg::PoseWithCovarianceStamped estimate;
      estimate.header.stamp = stamp;
      estimate.header.frame_id = "map";
      const Vec2 then = truth_at.at(stamp.ns);
      estimate.pose.pose = msg::toPose(Pose2D{then.x, then.y + 0.1, 0.0});
      bus.publish("/amcl_pose", estimate);
    }
    observer.step(now, false);
  }
  ASSERT_GT(sim.truth().pose.x, 1.2) << "the robot moved";
  const auto error = observer.localizationError();
  ASSERT_TRUE(error.has_value());
  EXPECT_NEAR(error->first, 0.1, 1e-9);
  EXPECT_NEAR(error->second, 0.1, 1e-9);
}

}  // namespace
}  // namespace dmsnav::eval
