// The replay's behavior-tree record (replay_trees.hpp): what a tree's status changes become, and
// that std's and dms's episodes carry their trees' transitions.

#include "../src/replay_trees.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>

#include "dmsnav/bt/factory.hpp"
#include "dmsnav/eval/replay_html.hpp"
#include "dmsnav/eval/result_json.hpp"
#include "dmsnav/eval/runner.hpp"
#include "dmsnav/eval/scenario.hpp"

namespace dmsnav::eval {
namespace {

namespace fs = std::filesystem;
const fs::path kData = DMSNAV_TEST_DATA_DIR;

// A tree that runs to completion every tick: BT.CPP resets every node to IDLE after it.
const char* kCheckTree = R"(<root BTCPP_format="4"><BehaviorTree ID="Main">
  <Sequence name="seq">
    <ScriptCondition name="check" code="flag"/>
    <AlwaysSuccess name="act"/>
  </Sequence>
</BehaviorTree></root>)";

struct Ticked {
  bt::BtFactory factory;
  bt::Tree tree;
  explicit Ticked(const char* xml) : tree(factory.createTreeFromText(xml)) {}
  void tick(int times) {
    for (int i = 0; i < times; ++i) {
      tree.manualClock()->advance(Duration::fromMilliseconds(100));
      tree.tickOnce();
    }
  }
};

std::vector<std::string> lines(const std::vector<TreeTransition>& transitions) {
  std::vector<std::string> out;
  for (const TreeTransition& t : transitions) {
    out.push_back(std::to_string(std::llround(t.t * 1000)) + " " + t.node + " " + t.from + ">" +
                  t.to);
  }
  return out;
}

TEST(TreeTransitionRecorder, ATreeThatRepeatsItselfEveryTickRecordsOnlyChanges) {
  Ticked f(kCheckTree);
  f.tree.rootBlackboard().set<bool>("flag", true);
  TreeTransitionRecorder recorder("supervisor", f.tree, 1000);
  f.tick(50);  // t = 0.1 .. 5.0 s, every node IDLE -> SUCCESS -> IDLE each time
  f.tree.rootBlackboard().set<bool>("flag", false);
  f.tick(3);  // t = 5.1 .. 5.3 s: the check fails, `act` is not ticked
  recorder.finish();
  EXPECT_EQ(lines(recorder.transitions()),
            (std::vector<std::string>{"100 seq IDLE>SUCCESS", "100 check IDLE>SUCCESS",
                                      "100 act IDLE>SUCCESS", "5100 seq SUCCESS>FAILURE",
                                      "5100 check SUCCESS>FAILURE", "5100 act SUCCESS>IDLE"}));
  EXPECT_GE(recorder.catalogue().raw_transitions, 50u * 6u) << "every reset was seen";
  EXPECT_EQ(recorder.catalogue().dropped_transitions, 0u);
  for (const TreeTransition& t : recorder.transitions()) EXPECT_EQ(t.tree, "supervisor");
}

TEST(TreeTransitionRecorder, CataloguesEveryNodeWithItsParent) {
  Ticked f(kCheckTree);
  TreeTransitionRecorder recorder("navigator", f.tree, 1000);
  const ReplayTree& tree = recorder.catalogue();
  ASSERT_EQ(tree.nodes.size(), 3u);
  EXPECT_EQ(tree.nodes[0].name, "seq");
  EXPECT_EQ(tree.nodes[0].id, "Sequence");
  EXPECT_EQ(tree.nodes[0].parent, uint16_t{0});
  EXPECT_EQ(tree.nodes[1].name, "check");
  EXPECT_EQ(tree.nodes[1].parent, tree.nodes[0].uid);
  EXPECT_EQ(tree.nodes[2].parent, tree.nodes[0].uid);
}

TEST(TreeTransitionRecorder, KeepsAtMostItsCapAndCountsTheRest) {
  Ticked f(kCheckTree);
  TreeTransitionRecorder recorder("navigator", f.tree, 2);
  f.tree.rootBlackboard().set<bool>("flag", true);
  f.tick(1);
  recorder.finish();
  EXPECT_EQ(recorder.transitions().size(), 2u);
  EXPECT_EQ(recorder.catalogue().dropped_transitions, 1u);
}

bool has(const std::vector<TreeTransition>& transitions, const std::string& tree,
         const std::string& name, const std::string& from, const std::string& to) {
  for (const TreeTransition& t : transitions) {
    if (t.tree == tree && t.name == name && t.from == from && t.to == to) return true;
  }
  return false;
}

/// `name`'s transitions, for failure messages.
std::string of(const std::vector<TreeTransition>& transitions, const std::string& name) {
  std::string out;
  for (const TreeTransition& t : transitions) {
    if (t.name == name) out += std::to_string(t.t) + " " + t.from + ">" + t.to + "\n";
  }
  return out;
}

/// Transitions are in time order, and each node's `from` is its previous `to` (IDLE first).
void expectConsistent(const ReplayData& replay) {
  std::map<std::pair<std::string, std::string>, std::string> last;
  double t = 0.0;
  for (const TreeTransition& transition : replay.tree_transitions) {
    EXPECT_GE(transition.t, t);
    t = transition.t;
    EXPECT_NE(transition.from, transition.to);
    auto [it, fresh] = last.try_emplace({transition.tree, transition.node}, "IDLE");
    EXPECT_EQ(transition.from, it->second) << transition.tree << " " << transition.node;
    it->second = transition.to;
  }
}

TEST(ReplayTrees, AStdEpisodeRecordsTheNavigatorTree) {
  const Scenario s = loadScenarioFile(kData / "room_nav.yaml");
  RunOptions options;
  options.record_replay = true;
  const EpisodeRun run = runEpisode(s, "std", 3, options);
  ASSERT_TRUE(run.replay.has_value());
  const ReplayData& replay = *run.replay;
  ASSERT_EQ(replay.trees.size(), 1u);
  EXPECT_EQ(replay.trees[0].name, "navigator");
  EXPECT_GT(replay.trees[0].nodes.size(), 10u);
  EXPECT_TRUE(has(replay.tree_transitions, "navigator", "NavigateRecovery", "RUNNING", "SUCCESS"));
  // The planner answers within the tick: the RateController's child succeeds once a second and
  // is not ticked in between, so it goes back to IDLE at the next tick, every time.
  const std::string plans = of(replay.tree_transitions, "ComputePathToPose");
  EXPECT_TRUE(has(replay.tree_transitions, "navigator", "ComputePathToPose", "IDLE", "SUCCESS"))
      << plans;
  EXPECT_TRUE(has(replay.tree_transitions, "navigator", "ComputePathToPose", "SUCCESS", "IDLE"))
      << plans;
  EXPECT_NE(plans.find("1.000000 IDLE>SUCCESS"), std::string::npos) << plans;
  EXPECT_NE(plans.find("1.010000 SUCCESS>IDLE"), std::string::npos) << plans;
  EXPECT_TRUE(has(replay.tree_transitions, "navigator", "FollowPath", "RUNNING", "SUCCESS"));
  expectConsistent(replay);
  EXPECT_LE(replay.tree_transitions.size(), replay.trees[0].raw_transitions);
}

TEST(ReplayTrees, ADmsEpisodeRecordsTheNavigatorAndTheSupervisorTree) {
  const Scenario s = loadScenarioFile(kData / "room_nav.yaml");
  RunOptions options;
  options.record_replay = true;
  const EpisodeRun run = runEpisode(s, "dms", 3, options);
  ASSERT_TRUE(run.replay.has_value());
  const ReplayData& replay = *run.replay;
  ASSERT_EQ(replay.trees.size(), 2u);
  EXPECT_EQ(replay.trees[0].name, "navigator");
  EXPECT_EQ(replay.trees[1].name, "supervisor");
  EXPECT_TRUE(has(replay.tree_transitions, "navigator", "NavigateRecovery", "RUNNING", "SUCCESS"));
  std::size_t supervisor = 0;
  for (const TreeTransition& t : replay.tree_transitions) supervisor += t.tree == "supervisor";
  EXPECT_GT(supervisor, 0u);
  expectConsistent(replay);
  // The supervisor's tree runs to completion at 10 Hz: most of its changes are resets.
  EXPECT_LT(supervisor, replay.trees[1].raw_transitions / 4);
  const std::string html = renderReplayHtml(replay);
  EXPECT_NE(html.find("\"name\":\"supervisor\""), std::string::npos);
}

TEST(ReplayTrees, RecordingTheTreesChangesNothingInTheEpisode) {
  const Scenario s = loadScenarioFile(kData / "room_nav.yaml");
  RunOptions options;
  options.record_replay = true;
  EpisodeResult with = runEpisode(s, "dms", 3, options).result;
  EpisodeResult without = runEpisode(s, "dms", 3).result;
  with.metrics.wall_time = without.metrics.wall_time = 0.0;
  EXPECT_EQ(toJson(with).dump(), toJson(without).dump());
}

TEST(ReplayHtml, TheSeedIsAStringWithEveryDigit) {
  ReplayData replay;
  replay.result.seed = std::numeric_limits<uint64_t>::max();
  const std::string html = renderReplayHtml(replay);
  EXPECT_NE(html.find("\"seed\":\"18446744073709551615\""), std::string::npos);
}

}  // namespace
}  // namespace dmsnav::eval
