#include "dmsnav/eval/replay_html.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "../src/replay_encoding.hpp"

namespace dmsnav::eval {
namespace {

/// A 60 s episode recorded at 10 frames/s with a full 360-beam scan, three pedestrians, plans,
/// tracks and a local costmap every second: the size budget's worst realistic case.
ReplayData sixtySecondEpisode() {
  ReplayData replay;
  replay.title = "dynamic_world_peds_1.0 std seed 7";
  replay.map.info.resolution = 0.05F;
  replay.map.info.width = 200;
  replay.map.info.height = 100;
  replay.map.data.assign(200 * 100, 0);
  for (uint32_t x = 0; x < 200; ++x) replay.map.data[x] = replay.map.data[99 * 200 + x] = 100;
  replay.footprint = rectangleFootprint(0.281, 0.306);
  replay.objects.push_back({{4.0, 1.0}, {4.3, 1.0}, {4.3, 1.3}, {4.0, 1.3}});
  replay.pedestrian_radii = {0.15, 0.15, 0.15};
  replay.goal = Pose2D{9.0, 2.5, 0.0};
  for (int i = 0; i < 60; ++i) {
    CostmapSnapshot snapshot;
    snapshot.t = i;
    snapshot.layer = "local";
    snapshot.info.resolution = 0.05F;
    snapshot.info.width = snapshot.info.height = 60;
    snapshot.info.origin.position.x = 0.1 * i;
    snapshot.data.assign(3600, 0);
    for (std::size_t k = 0; k < 3600; k += 7) snapshot.data[k] = static_cast<uint8_t>(k % 255);
    replay.costmaps.push_back(snapshot);
  }
  for (int f = 0; f <= 600; ++f) {
    ReplayFrame frame;
    frame.t = 0.1 * f;
    frame.robot =
        Pose2D{1.0 + 0.0133 * f, 2.5 + 0.3 * std::sin(0.05 * f), 0.1 * std::cos(0.05 * f)};
    for (int beam = 0; beam < 360; ++beam) {
      const double angle = beam * kPi / 180.0;
      const double range = 2.0 + std::sin(angle * 3 + f * 0.01);
      frame.scan_points.push_back(frame.robot.position() +
                                  Vec2{std::cos(angle), std::sin(angle)} * range);
    }
    for (int p = 0; p < 3; ++p)
      frame.pedestrians.push_back({3.0 + 2 * p, 2.5 + 2 * std::sin(0.1 * f + p)});
    for (int k = 0; k < 80; ++k)
      frame.global_plan.push_back({1.0 + 0.1 * k + (f / 50) * 0.01, 2.5});
    for (int k = 0; k < 20; ++k)
      frame.local_plan.push_back(frame.robot.position() + Vec2{0.05 * k, 0.0});
    frame.tracks.push_back({frame.pedestrians[0], {0.0, 1.0}});
    frame.blobs.push_back(frame.pedestrians[0]);
    frame.local_costmap = f / 10;
    replay.frames.push_back(frame);
  }
  for (int i = 0; i < 50; ++i) {
    replay.tree_transitions.push_back({0.5 * i, "navigator", "NavigateRecovery/FollowPath", "IDLE",
                                       i % 2 ? "RUNNING" : "SUCCESS"});
  }
  replay.result.scenario = "dynamic_world_peds_1.0";
  replay.result.system = "std";
  replay.result.seed = 7;
  replay.result.outcome = Outcome::kCollision;
  Event event;
  event.stamp = Time::fromSeconds(12.5);
  event.type = "contact";
  event.fields.push_back({"with", std::string("pedestrian </script><b>")});
  replay.result.events.push_back(event);
  return replay;
}

TEST(ReplayHtml, ASixtySecondEpisodeStaysUnderTwoMegabytes) {
  const std::string html = renderReplayHtml(sixtySecondEpisode());
  EXPECT_LT(html.size(), 2u * 1024 * 1024);
  RecordProperty("replay_bytes", static_cast<int>(html.size()));
}

TEST(ReplayHtml, IsSelfContained) {
  const std::string html = renderReplayHtml(sixtySecondEpisode());
  EXPECT_NE(html.find("<canvas id=\"view\""), std::string::npos);
  EXPECT_EQ(html.find("http://"), std::string::npos);
  EXPECT_EQ(html.find("https://"), std::string::npos);
  EXPECT_EQ(html.find("<script src"), std::string::npos);
  EXPECT_EQ(html.find("stylesheet"), std::string::npos);
  EXPECT_EQ(html.find("@import"), std::string::npos);
}

TEST(ReplayHtml, TextInTheDataCannotCloseTheScript) {
  const std::string html = renderReplayHtml(sixtySecondEpisode());
  // Exactly the two script elements of the page end; the event's "</script>" was escaped.
  std::size_t closes = 0;
  for (std::size_t at = html.find("</script>"); at != std::string::npos;
       at = html.find("</script>", at + 1)) {
    ++closes;
  }
  EXPECT_EQ(closes, 2u);
  EXPECT_NE(html.find("<\\/script>"), std::string::npos);
}

TEST(ReplayHtml, IsDeterministicAndKeepsEveryLayer) {
  const ReplayData replay = sixtySecondEpisode();
  const std::string html = renderReplayHtml(replay);
  EXPECT_EQ(html, renderReplayHtml(replay));
  for (const char* key :
       {"\"scan\"", "\"peds\"", "\"gplan\"", "\"lplan\"", "\"tracks\"", "\"blobs\"", "\"costmaps\"",
        "\"timeline\"", "\"footprint\"", "\"layer\":\"local\"", "NavigateRecovery/FollowPath"}) {
    EXPECT_NE(html.find(key), std::string::npos) << key;
  }
}

TEST(ReplayHtml, DropsFramesCloserThanTheMinimumPeriod) {
  ReplayData replay = sixtySecondEpisode();
  ReplayHtmlOptions sparse;
  sparse.min_frame_period = 1.0;
  const std::string html = renderReplayHtml(replay, sparse);
  EXPECT_NE(html.find("\"count\":61"), std::string::npos);
  EXPECT_LT(html.size(), renderReplayHtml(replay).size());
}

TEST(ReplayHtml, ATurnedCostmapCarriesItsYaw) {
  // A local costmap lives in the odom frame; placed in the map by map -> odom it may be turned,
  // and the viewer rotates it about its origin corner.
  ReplayData replay;
  CostmapSnapshot snapshot;
  snapshot.layer = "local";
  snapshot.info.resolution = 0.05F;
  snapshot.info.width = snapshot.info.height = 2;
  snapshot.info.origin = msg::toPose(Pose2D{1.0, 2.0, 0.5});
  snapshot.data.assign(4, 0);
  replay.costmaps.push_back(snapshot);
  snapshot.info.origin = msg::toPose(Pose2D{1.0, 2.0, 0.0});
  replay.costmaps.push_back(snapshot);
  const std::string html = renderReplayHtml(replay);
  EXPECT_NE(html.find("\"yaw\":0.5"), std::string::npos);
  EXPECT_EQ(html.find("\"yaw\"", html.find("\"yaw\":0.5") + 1), std::string::npos)
      << "an unturned grid has no yaw key";
  EXPECT_NE(html.find("ctx.rotate(-(c.yaw || 0))"), std::string::npos);
}

TEST(ReplayHtml, AnEmptyReplayStillRenders) {
  const ReplayData empty;
  const std::string html = renderReplayHtml(empty);
  EXPECT_NE(html.find("\"count\":0"), std::string::npos);
}

TEST(ReplayEncoding, IntStreamIsDeltaZigzagVarintBase64) {
  // 0 -> delta 0 -> 0x00; 1 -> +1 -> 0x02; -1 -> -2 -> 3 -> 0x03; 64 -> +65 -> 130 -> 0x82 0x01.
  EXPECT_EQ(encodeIntStream({0, 1, -1, 64}), base64({0x00, 0x02, 0x03, 0x82, 0x01}));
  // Stride 2: x and y each against their own previous value (10 -> 20 -> +10 twice, 5 -> 6 -> +1).
  EXPECT_EQ(encodeIntStream({10, 5, 20, 6}, 2), base64({20, 10, 20, 2}));
  EXPECT_EQ(base64({'M', 'a', 'n'}), "TWFu");
  EXPECT_EQ(base64({'M', 'a'}), "TWE=");
  EXPECT_EQ(encodeRunLength({5, 5, 5, 7}), base64({5, 3, 7, 1}));
  EXPECT_EQ(encodeRunLength(std::vector<uint8_t>(300, 9)), base64({9, 255, 9, 45}));
}

}  // namespace
}  // namespace dmsnav::eval
