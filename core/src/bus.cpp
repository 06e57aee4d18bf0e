#include "dmsnav/core/bus.hpp"

namespace dmsnav {

std::optional<Time> Bus::lastPublished(const std::string& topic) const {
  auto it = topics_.find(topic);
  if (it == topics_.end() || it->second->published == 0) return std::nullopt;
  return it->second->latest_time;
}

uint64_t Bus::publishedCount(const std::string& topic) const {
  auto it = topics_.find(topic);
  return it == topics_.end() ? 0 : it->second->published;
}

uint64_t Bus::rejectedCount(const std::string& topic) const {
  auto it = topics_.find(topic);
  return it == topics_.end() ? 0 : it->second->rejected;
}

std::vector<std::string> Bus::topicNames() const {
  std::vector<std::string> names;
  names.reserve(topics_.size());
  for (const auto& [name, topic] : topics_) names.push_back(name);
  return names;
}

}  // namespace dmsnav
