// Real files nobody on this project wrote (../shared/external, see its README): every Nav2 tree
// validates against the Nav2 model catalogue, BT.CPP 4.10's own test files load or fail as
// BT.CPP 4.10 does, and Nav2's docking example is rejected precisely.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "dmsnav/bt/factory.hpp"

namespace dmsnav::bt {
namespace {

namespace fs = std::filesystem;

fs::path external() { return fs::path(DMSNAV_SHARED_DIR) / "external"; }

#define SKIP_WITHOUT_SHARED()                                                         \
  if (!fs::is_directory(external())) {                                                \
    GTEST_SKIP() << "no " << external() << " (external data is not part of a clone)"; \
  }

std::vector<fs::path> xmlFilesIn(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    if (e.path().extension() == ".xml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

void validateAll(const std::string& release) {
  BtFactory factory;
  registerNav2NodeModels(factory);
  const auto files = xmlFilesIn(external() / "nav2" / release / "behavior_trees");
  ASSERT_GE(files.size(), 10U);
  for (const auto& file : files) {
    EXPECT_NO_THROW(factory.validateFile(file)) << file;
    try {
      factory.validateFile(file);
    } catch (const std::exception& e) {
      ADD_FAILURE() << e.what();
    }
  }
}

TEST(ExternalFiles, EveryNav2HumbleTreeValidates) {
  SKIP_WITHOUT_SHARED();
  validateAll("humble");
}

TEST(ExternalFiles, EveryNav2JazzyTreeValidates) {
  SKIP_WITHOUT_SHARED();
  validateAll("jazzy");
}

TEST(ExternalFiles, HumbleTreesAreReadAsV3WithAWarning) {
  SKIP_WITHOUT_SHARED();
  BtFactory factory;
  registerNav2NodeModels(factory);
  factory.validateFile(external() /
                       "nav2/humble/behavior_trees/"
                       "navigate_to_pose_w_replanning_goal_patience_and_recovery.xml");
  ASSERT_FALSE(factory.warnings().empty());
  EXPECT_NE(factory.warnings().front().find("version 3"), std::string::npos);
}

/// The line of the first `needle` outside XML comments.
int lineOf(const fs::path& file, const std::string& needle) {
  std::ifstream in(file);
  std::string line;
  bool in_comment = false;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find("<!--") != std::string::npos) in_comment = true;
    if (!in_comment && line.find(needle) != std::string::npos) return n;
    if (line.find("-->") != std::string::npos) in_comment = false;
  }
  return 0;
}

TEST(ExternalFiles, DockingExampleIsRejectedAtTheLowercaseInverter) {
  SKIP_WITHOUT_SHARED();
  const fs::path file = external() / "nav2/jazzy/docking_application_example.xml";
  BtFactory factory;
  registerNav2NodeModels(factory);
  try {
    factory.validateFile(file);
    FAIL() << "docking_application_example.xml was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_EQ(e.line(), lineOf(file, "<inverter>"));
    EXPECT_GT(e.line(), 20);  // not the one in the comment
    EXPECT_EQ(e.found(), "inverter");
    EXPECT_NE(std::string(e.what()).find("did you mean <Inverter>"), std::string::npos);
  }
}

/// BT.CPP's example nodes (sample_nodes/dummy_nodes) that its test files name.
void registerBtcppExampleNodes(BtFactory& factory) {
  auto ok = [](TreeNode&) { return NodeStatus::SUCCESS; };
  factory.registerSimpleAction("SaySomething", ok, {InputPort<std::string>("message")});
  factory.registerSimpleAction("SayHello", ok);
  factory.registerSimpleCondition("CheckBattery", ok);
  factory.registerSimpleCondition("CheckTemperature", ok);
  factory.registerSimpleAction("OpenGripper", ok);
  factory.registerSimpleAction("CloseGripper", ok);
}

enum class Outcome { kRuns, kCreateFails, kLoadFails };

struct BtcppCase {
  const char* file;
  Outcome outcome;
  const char* why;  // the BT.CPP 4.10 check that decides it
  /// Tree to create after registration; nullptr: createTreeFromFile (main_tree_to_execute or
  /// the only tree).
  const char* tree_id = nullptr;
};

// Derived from BT.CPP 4.10's xml_parsing.cpp (VerifyXML at load, createNodeFromXML at
// creation); see docs/bt.md. None of the tests/trees files is an include cycle: each
// include resolves to a different file.
const BtcppCase kBtcppCases[] = {
    {"fuzzing/corpus/bt_corpus/corpus1.xml", Outcome::kRuns, "plain sequence"},
    {"fuzzing/corpus/bt_corpus/corpus2.xml", Outcome::kCreateFails,
     "Timeout has no port timeout_ms (it is msec)"},
    {"fuzzing/corpus/bt_corpus/corpus3.xml", Outcome::kLoadFails,
     "SubTree ID 'SubTree' is the name of a registered node"},
    {"fuzzing/corpus/bt_corpus/corpus4.xml", Outcome::kLoadFails,
     "ForceSuccess must have exactly 1 child"},
    {"examples/test_files/Check.xml", Outcome::kRuns, "no BTCPP_format: a warning only"},
    {"examples/test_files/subtrees/Talk.xml", Outcome::kRuns, "explicit <Action ID>"},
    {"examples/test_files/subtree_test.xml", Outcome::kLoadFails,
     "<CheckStatus/> names a tree in compact syntax: 'Node not recognized'"},
    {"examples/test_files/log_test.xml", Outcome::kRuns,
     "two trees and no main_tree_to_execute: BT.CPP's example creates \"Main\" by name", "Main"},
    {"tests/trees/parent_no_include.xml", Outcome::kRuns, ""},
    {"tests/trees/parent_include_child.xml", Outcome::kRuns, ""},
    {"tests/trees/parent_include_child_include_child.xml", Outcome::kRuns, ""},
    {"tests/trees/parent_include_child_include_sibling.xml", Outcome::kRuns, ""},
    {"tests/trees/parent_include_child_include_parent.xml", Outcome::kRuns,
     "includes ../parent_no_include.xml, not itself"},
    {"tests/trees/child/child_no_include.xml", Outcome::kRuns, ""},
    {"tests/trees/child/child_include_child.xml", Outcome::kRuns, ""},
    {"tests/trees/child/child_include_sibling.xml", Outcome::kRuns, ""},
    {"tests/trees/child/child_include_parent.xml", Outcome::kRuns, ""},
    {"tests/trees/child/child/child_child_no_include.xml", Outcome::kRuns, ""},
};

TEST(ExternalFiles, BtcppFilesLoadOrFailAsBtcpp410Does) {
  SKIP_WITHOUT_SHARED();
  const fs::path root = external() / "btcpp";
  ASSERT_EQ(xmlFilesIn(root).size(), std::size(kBtcppCases)) << "a file without expectation";
  for (const BtcppCase& c : kBtcppCases) {
    SCOPED_TRACE(std::string(c.file) + ": " + c.why);
    BtFactory factory;
    registerBtcppExampleNodes(factory);
    const fs::path file = root / c.file;
    if (c.outcome == Outcome::kLoadFails) {
      EXPECT_THROW(factory.registerBehaviorTreeFromFile(file), InputError);
      continue;
    }
    ASSERT_NO_THROW(factory.registerBehaviorTreeFromFile(file));
    if (c.outcome == Outcome::kCreateFails) {
      EXPECT_THROW(factory.createTreeFromFile(file), InputError);
      continue;
    }
    if (c.tree_id != nullptr) {
      EXPECT_THROW(factory.createTreeFromFile(file), InputError);
    }
    Tree tree =
        c.tree_id != nullptr ? factory.createTree(c.tree_id) : factory.createTreeFromFile(file);
    EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  }
}

TEST(ExternalFiles, CompactSubtreeFailsAtItsLine) {
  SKIP_WITHOUT_SHARED();
  BtFactory factory;
  registerBtcppExampleNodes(factory);
  const fs::path file = external() / "btcpp/examples/test_files/subtree_test.xml";
  try {
    factory.registerBehaviorTreeFromFile(file);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.found(), "CheckStatus");
    EXPECT_EQ(e.line(), lineOf(file, "<CheckStatus/>"));
  }
}

TEST(ExternalFiles, LogTestSleepsOnSimulatedTime) {
  SKIP_WITHOUT_SHARED();
  BtFactory factory;
  factory.registerBehaviorTreeFromFile(external() / "btcpp/examples/test_files/log_test.xml");
  Tree tree = factory.createTree("Main");
  EXPECT_EQ(tree.tickWhileRunning(), NodeStatus::SUCCESS);
  EXPECT_EQ(tree.now().ns, Duration::fromMilliseconds(600).ns);  // two Sleep msec=300
}

TEST(ExternalFiles, Nav2CatalogueCoversBothModelFiles) {
  SKIP_WITHOUT_SHARED();
  BtFactory factory;
  registerNav2NodeModels(factory);
  for (const char* release : {"humble", "jazzy"}) {
    // The model file loads as a tree file (a TreeNodesModel and no trees)...
    BtFactory reference;
    EXPECT_NO_THROW(reference.registerBehaviorTreeFromFile(external() / "nav2" / release /
                                                           "nav2_tree_nodes.xml"));
    // ...and every ID it declares is in the catalogue.
    std::ifstream in(external() / "nav2" / release / "nav2_tree_nodes.xml");
    std::stringstream text;
    text << in.rdbuf();
    const std::string xml = text.str();
    size_t pos = 0;
    int checked = 0;
    while ((pos = xml.find(" ID=\"", pos)) != std::string::npos) {
      pos += 5;
      const std::string id = xml.substr(pos, xml.find('"', pos) - pos);
      ASSERT_EQ(factory.manifests().count(id), 1U) << release << ": " << id;
      ++checked;
    }
    EXPECT_GT(checked, 40) << release;
  }
}

}  // namespace
}  // namespace dmsnav::bt
