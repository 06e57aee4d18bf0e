#include <cstdio>
#include <string>

#include "dmsnav/bt/loggers.hpp"

namespace dmsnav::bt {

StatusChangeLogger::StatusChangeLogger(Tree& tree) : context_(tree.context()) {
  observer_id_ = tree.addObserver(
      [this](Time time, const TreeNode& node, NodeStatus previous, NodeStatus status) {
        if (!enabled_) return;
        if (status == NodeStatus::IDLE && !show_idle_) return;
        callback(time, node, previous, status);
      });
}

StatusChangeLogger::~StatusChangeLogger() {
  if (auto context = context_.lock()) context->observers.erase(observer_id_);
}

ConsoleLogger::ConsoleLogger(Tree& tree, std::ostream& out) : StatusChangeLogger(tree), out_(out) {}

void ConsoleLogger::callback(Time time, const TreeNode& node, NodeStatus previous,
                             NodeStatus status) {
  char stamp[32];
  std::snprintf(stamp, sizeof(stamp), "[%9.3f s] ", time.seconds());
  out_ << stamp << node.fullPath() << ": " << toString(previous) << " -> " << toString(status)
       << '\n';
}

namespace {
/// JSON string escaping (RFC 8259): quotes, backslash and control characters.
std::string jsonString(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\r':
        out += "\\r";
        break;
      case '\t':
        out += "\\t";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof(buffer), "\\u%04x", static_cast<unsigned>(c));
          out += buffer;
        } else {
          out += c;
        }
    }
  }
  return out + "\"";
}
}  // namespace

JsonLinesLogger::JsonLinesLogger(Tree& tree, std::ostream& out)
    : StatusChangeLogger(tree), out_(out) {}

void JsonLinesLogger::callback(Time time, const TreeNode& node, NodeStatus previous,
                               NodeStatus status) {
  out_ << "{\"t\":" << convertToString(time.seconds()) << ",\"t_ns\":" << time.ns
       << ",\"uid\":" << node.uid() << ",\"node\":" << jsonString(node.fullPath()) << ",\"from\":\""
       << toString(previous) << "\",\"to\":\"" << toString(status) << "\"}\n";
}

}  // namespace dmsnav::bt
