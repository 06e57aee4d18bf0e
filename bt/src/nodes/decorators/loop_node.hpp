#pragma once
// LoopInt / LoopBool / LoopDouble / LoopString (BT.CPP 4.x loop_node.h): pops one value per
// child run from `queue` into `value` and ticks the child; RUNNING while values remain,
// `if_empty` when the queue is empty at the start, FAILURE when the child fails.
//
// `queue` is a literal "a;b;c", a blackboard std::shared_ptr<std::deque<T>> (popped in place,
// BT.CPP's SharedQueue, shared with whoever wrote it), a std::vector<T> (copied) or a string.

#include <deque>
#include <memory>
#include <stdexcept>
#include <vector>

#include "dmsnav/bt/control_node.hpp"

namespace dmsnav::bt {

template <typename T>
using SharedQueue = std::shared_ptr<std::deque<T>>;

template <typename T>
class LoopNode : public DecoratorNode {
 public:
  LoopNode(const std::string& name, const NodeConfig& config) : DecoratorNode(name, config) {
    auto it = config.input_ports.find("queue");
    if (it != config.input_ports.end() && !remappedKey("queue", it->second)) {
      try {
        static_queue_ = parse(it->second);
      } catch (const std::exception& e) {
        throw PortValueError("queue", e.what());
      }
    }
  }
  static PortsList providedPorts() {
    return {
        Required(BidirectionalPort("queue", "values to loop over: a;b;c or a blackboard queue")),
        InputPort<NodeStatus>("if_empty", NodeStatus::SUCCESS,
                              "status when the queue is empty: SUCCESS, FAILURE, SKIPPED"),
        OutputPort<T>("value", "the current value")};
  }

  void halt() override {
    child_running_ = false;
    DecoratorNode::halt();
  }

 protected:
  NodeStatus tick() override {
    if (status() == NodeStatus::IDLE) {
      child_running_ = false;
      // A literal queue restarts from its first value each time the node starts.
      current_ = static_queue_ ? std::make_shared<std::deque<T>>(*static_queue_) : nullptr;
    }
    bool popped = false;
    if (!child_running_) {
      if (!static_queue_) readQueue();
      if (current_ && !current_->empty()) {
        T value = std::move(current_->front());
        current_->pop_front();
        popped = true;
        auto written = setOutput<T>("value", value);
        if (!written) throw std::runtime_error(written.error());
      }
    }
    if (!popped && !child_running_) {
      auto if_empty = getInput<NodeStatus>("if_empty");
      if (!if_empty) throw std::runtime_error(if_empty.error());
      return *if_empty;
    }
    if (status() == NodeStatus::IDLE) setStatus(NodeStatus::RUNNING);
    const NodeStatus result = child()->executeTick();
    child_running_ = result == NodeStatus::RUNNING;
    if (isStatusCompleted(result)) resetChild();
    return result == NodeStatus::FAILURE ? NodeStatus::FAILURE : NodeStatus::RUNNING;
  }

 private:
  static SharedQueue<T> parse(const std::string& text) {
    auto queue = std::make_shared<std::deque<T>>();
    for (std::string_view part : splitString(text, ';')) {
      queue->push_back(convertFromString<T>(part));
    }
    return queue;
  }

  void readQueue() {
    auto it = config().input_ports.find("queue");
    if (it == config().input_ports.end()) throw std::runtime_error("port [queue] is not set");
    auto key = remappedKey("queue", it->second);
    const Blackboard::Entry* entry = key ? config().blackboard->getEntry(*key) : nullptr;
    if (entry == nullptr || !entry->value.has_value()) {
      if (!current_) return;  // nothing to read: treated as an empty queue
      return;
    }
    if (const auto* shared = std::any_cast<SharedQueue<T>>(&entry->value)) {
      current_ = *shared;
    } else if (!current_) {
      if (const auto* vec = std::any_cast<std::vector<T>>(&entry->value)) {
        current_ = std::make_shared<std::deque<T>>(vec->begin(), vec->end());
      } else if (const auto* text = std::any_cast<std::string>(&entry->value)) {
        current_ = parse(*text);
      } else {
        throw std::runtime_error(
            "LoopNode: port [queue] must hold a SharedQueue<T>, a std::vector<T> or a string");
      }
    }
  }

  SharedQueue<T> static_queue_;
  SharedQueue<T> current_;
  bool child_running_{false};
};

}  // namespace dmsnav::bt
