#include "dmsnav/bt/tree.hpp"

namespace dmsnav::bt {

namespace {
constexpr Duration kDefaultSleep = Duration::fromMilliseconds(10);  // BT.CPP's sleep_time
// BT.CPP re-ticks without bound while nodes emit wake-up signals, so
// RetryUntilSuccessful(num_attempts=-1) over an instant failure never returns from tickOnce.
// dmsnav returns RUNNING after this many extra ticks instead (docs/bt.md).
constexpr int kMaxWakeUpTicks = 1000;
}  // namespace

Tree::Tree()
    : manual_clock_(std::make_unique<ManualClock>()), context_(std::make_shared<TreeContext>()) {
  ManualClock* clock = manual_clock_.get();
  context_->clock = [clock] { return clock->now(); };
}

Tree::~Tree() {
  // BT.CPP halts on destruction so that asynchronous actions get onHalted.
  if (!nodes_.empty()) haltTree();
}

Tree::Tree(Tree&&) noexcept = default;
Tree& Tree::operator=(Tree&& other) noexcept {
  if (this != &other) {
    if (!nodes_.empty()) haltTree();
    manual_clock_ = std::move(other.manual_clock_);
    context_ = std::move(other.context_);
    blackboards_ = std::move(other.blackboards_);
    nodes_ = std::move(other.nodes_);
    subtrees_ = std::move(other.subtrees_);
  }
  return *this;
}

TreeNode* Tree::rootNode() const { return nodes_.empty() ? nullptr : nodes_.front().get(); }

Blackboard& Tree::rootBlackboard() { return *blackboards_.front(); }
const Blackboard& Tree::rootBlackboard() const { return *blackboards_.front(); }

NodeStatus Tree::tickExactlyOnce() {
  TreeNode* root = rootNode();
  DMSNAV_ASSERT(root != nullptr);
  context_->wake_up_requested = false;
  const NodeStatus status = root->executeTick();
  if (isStatusCompleted(status)) root->resetStatus();
  return status;
}

NodeStatus Tree::tickOnce() {
  TreeNode* root = rootNode();
  DMSNAV_ASSERT(root != nullptr);
  context_->wake_up_requested = false;
  NodeStatus status = root->executeTick();
  // BT.CPP 4.x: a wake-up signal during the tick asks for another tick at once.
  for (int extra = 0;
       extra < kMaxWakeUpTicks && status == NodeStatus::RUNNING && context_->wake_up_requested;
       ++extra) {
    context_->wake_up_requested = false;
    status = root->executeTick();
  }
  if (isStatusCompleted(status)) root->resetStatus();
  return status;
}

NodeStatus Tree::tickWhileRunning(const std::function<void()>& sleep) {
  NodeStatus status = tickOnce();
  while (status == NodeStatus::RUNNING) {
    if (sleep) {
      sleep();
    } else if (manual_clock_) {
      manual_clock_->advance(kDefaultSleep);
    }
    status = tickOnce();
  }
  return status;
}

void Tree::haltTree() {
  TreeNode* root = rootNode();
  if (root == nullptr) return;
  if (root->status() == NodeStatus::RUNNING) root->haltNode();
  root->resetStatus();
}

void Tree::applyVisitor(const std::function<void(const TreeNode&)>& visitor) const {
  for (const auto& node : nodes_) visitor(*node);
}

void Tree::applyVisitor(const std::function<void(TreeNode&)>& visitor) {
  for (const auto& node : nodes_) visitor(*node);
}

TreeNode* Tree::nodeByUid(uint16_t uid) const {
  if (uid == 0 || uid > nodes_.size()) return nullptr;
  return nodes_[uid - 1].get();
}

Time Tree::now() const { return context_->now(); }

int Tree::addObserver(StatusObserver observer) {
  const int id = context_->next_observer_id++;
  context_->observers.emplace(id, std::move(observer));
  return id;
}

void Tree::removeObserver(int id) { context_->observers.erase(id); }

}  // namespace dmsnav::bt
