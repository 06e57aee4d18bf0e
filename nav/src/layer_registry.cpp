#include "dmsnav/nav/layer_registry.hpp"

#include <stdexcept>

#include "dmsnav/core/error.hpp"
#include "dmsnav/nav/layers/inflation_layer.hpp"
#include "dmsnav/nav/layers/obstacle_layer.hpp"
#include "dmsnav/nav/layers/static_layer.hpp"

namespace dmsnav::nav {

LayerRegistry LayerRegistry::withBuiltins() {
  LayerRegistry r;
  r.add("nav2_costmap_2d::StaticLayer",
        [](const LayerConfig& c, const LayerContext& ctx, ParamReport& rep) {
          return std::make_unique<StaticLayer>(c, ctx, rep);
        });
  r.add("nav2_costmap_2d::ObstacleLayer",
        [](const LayerConfig& c, const LayerContext& ctx, ParamReport& rep) {
          return std::make_unique<ObstacleLayer>(c, ctx, rep, false);
        });
  r.add("nav2_costmap_2d::VoxelLayer",
        [](const LayerConfig& c, const LayerContext& ctx, ParamReport& rep) {
          return std::make_unique<ObstacleLayer>(c, ctx, rep, true);
        });
  r.add("nav2_costmap_2d::InflationLayer",
        [](const LayerConfig& c, const LayerContext& ctx, ParamReport& rep) {
          return std::make_unique<InflationLayer>(c, ctx, rep);
        });
  return r;
}

std::string LayerRegistry::canonicalName(const std::string& plugin) {
  const auto slash = plugin.find('/');
  if (slash == std::string::npos) return plugin;
  return plugin.substr(0, slash) + "::" + plugin.substr(slash + 1);
}

void LayerRegistry::add(const std::string& plugin, LayerFactory factory) {
  const std::string name = canonicalName(plugin);
  if (factories_.count(name) != 0) {
    throw std::logic_error("costmap layer plugin '" + name + "' registered twice");
  }
  factories_[name] = std::move(factory);
}

bool LayerRegistry::has(const std::string& plugin) const {
  return factories_.count(canonicalName(plugin)) != 0;
}

std::vector<std::string> LayerRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& [name, factory] : factories_) out.push_back(name);
  return out;
}

std::unique_ptr<Layer> LayerRegistry::create(const LayerConfig& config, const LayerContext& context,
                                             ParamReport& report) const {
  auto it = factories_.find(canonicalName(config.plugin));
  if (it == factories_.end()) {
    std::string list;
    for (const auto& n : names()) list += (list.empty() ? "" : ", ") + n;
    std::string file = config.path;
    int line = 0;
    for (const auto& n : config.params) {
      if (n.has("plugin")) {
        file = n.file();
        line = n["plugin"].line();
      }
    }
    throw InputError(file, line, config.path + ".plugin",
                     "a known costmap layer plugin (one of: " + list + ")", config.plugin);
  }
  return it->second(config, context, report);
}

}  // namespace dmsnav::nav
