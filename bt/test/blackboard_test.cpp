#include "dmsnav/bt/blackboard.hpp"

#include <gtest/gtest.h>

namespace dmsnav::bt {
namespace {

TEST(Blackboard, StoresAndReadsTypedValues) {
  Blackboard bb;
  bb.set("answer", 42);
  bb.set<std::string>("name", "robot");
  EXPECT_EQ(bb.get<int>("answer").value(), 42);
  EXPECT_EQ(bb.get<std::string>("name").value(), "robot");
  EXPECT_FALSE(bb.get<int>("missing"));
}

TEST(Blackboard, ConvertsStringEntriesOnRead) {
  Blackboard bb;
  bb.set<std::string>("speed", "0.5");
  EXPECT_DOUBLE_EQ(bb.get<double>("speed").value(), 0.5);
  bb.set<std::string>("pose", "1;2;0.5");
  EXPECT_EQ(bb.get<Pose2D>("pose").value(), (Pose2D{1, 2, 0.5}));
  EXPECT_FALSE(bb.get<int>("speed"));
}

TEST(Blackboard, RejectsAnotherTypeInATypedEntry) {
  Blackboard bb;
  bb.set("count", 3);
  EXPECT_THROW(bb.set("count", 2.5), std::logic_error);
}

TEST(Blackboard, RemappedKeyReadsTheParentEntry) {
  Blackboard parent;
  Blackboard child(&parent);
  child.addSubtreeRemapping("target", "goal");
  parent.set("goal", 7);
  EXPECT_EQ(child.get<int>("target").value(), 7);
  child.set("target", 9);
  EXPECT_EQ(parent.get<int>("goal").value(), 9);
  child.set("local", 1);
  EXPECT_FALSE(parent.get<int>("local"));
}

TEST(Blackboard, AutoremapSharesKeysExceptPrivateOnes) {
  Blackboard parent;
  Blackboard child(&parent);
  child.enableAutoRemapping(true);
  child.set("shared", 1);
  child.set("_private", 2);
  EXPECT_EQ(parent.get<int>("shared").value(), 1);
  EXPECT_FALSE(parent.get<int>("_private"));
  EXPECT_EQ(child.get<int>("_private").value(), 2);
}

TEST(Blackboard, AtPrefixAlwaysMeansTheRoot) {
  Blackboard root;
  Blackboard middle(&root);
  Blackboard leaf(&middle);
  leaf.set("@battery", 0.5);
  EXPECT_DOUBLE_EQ(root.get<double>("battery").value(), 0.5);
  EXPECT_DOUBLE_EQ(leaf.get<double>("@battery").value(), 0.5);
  EXPECT_FALSE(leaf.get<double>("battery"));
}

TEST(Blackboard, EveryWriteIncrementsTheSequenceId) {
  Blackboard bb;
  bb.set("x", 1);
  const uint64_t first = bb.getEntry("x")->sequence_id;
  bb.set("x", 1);
  EXPECT_EQ(bb.getEntry("x")->sequence_id, first + 1);
}

}  // namespace
}  // namespace dmsnav::bt
