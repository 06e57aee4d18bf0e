#pragma once
// How a replay reaches the behavior trees of the system under test, and how it records them.
// Private to eval.
//
// The runner builds the system before the replay recorder and hands the recorder only the bus and
// the simulator. A system that runs trees offers them on an eval-private bus service
// (BehaviorTreesOffer, a member of the system); the recorder asks for them when, and only when, it
// records a replay, and attaches a TreeTransitionRecorder to each. An episode without a replay
// never observes a tree: bt's status changes notify nobody and cost nothing.

#include <string>
#include <vector>

#include "dmsnav/bt/loggers.hpp"
#include "dmsnav/bt/tree.hpp"
#include "dmsnav/core/bus.hpp"
#include "dmsnav/eval/episode.hpp"

namespace dmsnav::eval {

inline constexpr const char* kBehaviorTreesService = "/dmsnav/eval/behavior_trees";

struct BehaviorTreesRequest {};
struct NamedTree {
  std::string name{};  ///< "navigator", "supervisor"
  bt::Tree* tree{nullptr};
};
struct BehaviorTreesResponse {
  std::vector<NamedTree> trees{};
};

/// Offers `trees` on kBehaviorTreesService while it lives. Declare it after the trees' owners so
/// it goes first.
class BehaviorTreesOffer {
 public:
  BehaviorTreesOffer(Bus& bus, std::vector<NamedTree> trees);
  ~BehaviorTreesOffer();
  BehaviorTreesOffer(const BehaviorTreesOffer&) = delete;
  BehaviorTreesOffer& operator=(const BehaviorTreesOffer&) = delete;

 private:
  Bus& bus_;
};

/// The trees offered on `bus` (none when no system offers any).
std::vector<NamedTree> offeredTrees(Bus& bus);

/// Records one tree's node status changes for the replay, one instant at a time: every change a
/// tree makes at one simulated time (its tick, re-ticks on a wake-up, a halt from outside) is
/// folded into one status per node, and only a node whose folded status differs from the
/// previous instant's gives a TreeTransition. A node that completed and was reset to IDLE in the
/// same instant (BT.CPP resets the children of a completed control node, and tickOnce a
/// completed root) keeps its result, as Groot2 shows it; a node that was RUNNING and halted shows
/// IDLE. So a condition that answers the same every tick, or a tree that runs to completion
/// every tick with the same results, records nothing after its first instant. A node that is not
/// ticked in a later instant of the tree goes to IDLE then. At most `max_transitions` are kept;
/// later ones are counted in ReplayTree::dropped_transitions.
class TreeTransitionRecorder : public bt::StatusChangeLogger {
 public:
  TreeTransitionRecorder(std::string name, bt::Tree& tree, std::size_t max_transitions);
  /// Folds the last instant; call once the episode has ended.
  void finish();
  const ReplayTree& catalogue() const { return catalogue_; }
  std::vector<TreeTransition>& transitions() { return transitions_; }

 protected:
  void callback(Time time, const bt::TreeNode& node, bt::NodeStatus previous,
                bt::NodeStatus status) override;

 private:
  struct NodeState {
    const bt::TreeNode* node{nullptr};
    bt::NodeStatus actual{bt::NodeStatus::IDLE};  ///< the node's status now
    bt::NodeStatus shown{bt::NodeStatus::IDLE};   ///< the folded status last recorded
    /// The last completion (SUCCESS, FAILURE, SKIPPED) in the pending instant, if any.
    std::optional<bt::NodeStatus> completed{};
  };
  void fold();

  ReplayTree catalogue_{};
  std::size_t max_transitions_;
  std::vector<NodeState> nodes_{};  ///< by uid - 1
  std::optional<Time> pending_{};   ///< the instant whose changes are not folded yet
  std::vector<TreeTransition> transitions_{};
};

}  // namespace dmsnav::eval
