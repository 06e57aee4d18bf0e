#pragma once
/// Transition loggers: every status change of every node of a tree, stamped with the tick
/// clock (simulated time). A logger may outlive its tree; it then records nothing more.

#include <memory>
#include <ostream>

#include "dmsnav/bt/tree.hpp"

namespace dmsnav::bt {

/// Base of the loggers (BT.CPP's StatusChangeLogger): subscribes on construction,
/// unsubscribes on destruction.
class StatusChangeLogger {
 public:
  explicit StatusChangeLogger(Tree& tree);
  virtual ~StatusChangeLogger();
  StatusChangeLogger(const StatusChangeLogger&) = delete;
  StatusChangeLogger& operator=(const StatusChangeLogger&) = delete;

  void setEnabled(bool enabled) { enabled_ = enabled; }
  /// Whether transitions to IDLE (resets after completion, halts) are reported; default true.
  void setShowTransitionToIdle(bool show) { show_idle_ = show; }

 protected:
  /// `time` is the tick clock's time of the change.
  virtual void callback(Time time, const TreeNode& node, NodeStatus previous,
                        NodeStatus status) = 0;

 private:
  std::weak_ptr<TreeContext> context_;
  int observer_id_{0};
  bool enabled_{true};
  bool show_idle_{true};
};

/// Human-readable lines: `[   1.250 s] ComputePathToPose::3: IDLE -> RUNNING`.
class ConsoleLogger : public StatusChangeLogger {
 public:
  ConsoleLogger(Tree& tree, std::ostream& out);

 protected:
  void callback(Time time, const TreeNode& node, NodeStatus previous, NodeStatus status) override;

 private:
  std::ostream& out_;
};

/// One JSON object per line:
/// `{"t":1.25,"t_ns":1250000000,"uid":3,"node":"ComputePathToPose::3","from":"IDLE","to":"RUNNING"}`
/// (`t` in seconds of simulated time).
class JsonLinesLogger : public StatusChangeLogger {
 public:
  JsonLinesLogger(Tree& tree, std::ostream& out);

 protected:
  void callback(Time time, const TreeNode& node, NodeStatus previous, NodeStatus status) override;

 private:
  std::ostream& out_;
};

}  // namespace dmsnav::bt
