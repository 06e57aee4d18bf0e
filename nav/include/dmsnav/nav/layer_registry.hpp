#pragma once
/// Costmap layer plugins by their Nav2 names (pluginlib's role). Built-ins are registered by
/// withBuiltins(); a higher layer (the dynamic-obstacle system) adds its own factory under its
/// own plugin name before the stack is built. "pkg::Type" and Humble's "pkg/Type" are the same.

#include <map>
#include <string>
#include <vector>

#include "dmsnav/nav/layer.hpp"

namespace dmsnav::nav {

class LayerRegistry {
 public:
  /// A registry with nav2_costmap_2d::StaticLayer, ObstacleLayer, VoxelLayer, InflationLayer.
  static LayerRegistry withBuiltins();

  /// Registers `factory` under `plugin`; registering a name twice is a programmer error.
  void add(const std::string& plugin, LayerFactory factory);
  bool has(const std::string& plugin) const;
  /// Creates the layer; an unknown plugin name is an InputError at the config's `plugin` key that
  /// lists the known names.
  std::unique_ptr<Layer> create(const LayerConfig& config, const LayerContext& context,
                                ParamReport& report) const;
  std::vector<std::string> names() const;

  /// "pkg/Type" -> "pkg::Type".
  static std::string canonicalName(const std::string& plugin);

 private:
  std::map<std::string, LayerFactory> factories_;
};

}  // namespace dmsnav::nav
