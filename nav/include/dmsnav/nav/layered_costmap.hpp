#pragma once
/// The master grid and its layers (nav2_costmap_2d::LayeredCostmap): each update asks every
/// enabled layer for bounds (which may only grow), resets the master inside them and lets every
/// layer write its costs, in plugin order.

#include <memory>
#include <string>
#include <vector>

#include "dmsnav/core/geometry.hpp"
#include "dmsnav/nav/costmap_2d.hpp"
#include "dmsnav/nav/layer.hpp"

namespace dmsnav::nav {

class LayeredCostmap {
 public:
  /// `track_unknown` makes the master's default kNoInformation (else kFreeSpace).
  LayeredCostmap(bool rolling_window, bool track_unknown);

  void addLayer(std::unique_ptr<Layer> layer);
  const std::vector<std::unique_ptr<Layer>>& layers() const { return layers_; }
  Layer* findLayer(const std::string& name);

  /// Resizes the master and tells every layer (Nav2's resizeMap).
  void resizeMap(int size_x, int size_y, double resolution, Vec2 origin);
  /// One update at `robot` (costmap frame). Throws std::logic_error naming a layer that shrank
  /// the bounds. Returns the window that changed.
  CellWindow updateMap(const Pose2D& robot);
  /// Every layer current (observation sources on time).
  bool isCurrent() const;
  /// Clear services: all layers reset (clear_entirely) and the master refilled.
  void resetLayers();
  /// Resets the clearable layers inside / outside a square of side `reset_distance` around
  /// `robot` (ClearCostmapAroundRobot / ExceptRegion), then refills the master on next update.
  void clearAroundRobot(const Pose2D& robot, double reset_distance, bool invert);

  void setFootprint(const Polygon& footprint);
  const Polygon& footprint() const { return footprint_; }
  double inscribedRadius() const { return inscribed_radius_; }
  double circumscribedRadius() const { return circumscribed_radius_; }

  Costmap2D& costmap() { return master_; }
  const Costmap2D& costmap() const { return master_; }
  bool isRolling() const { return rolling_; }
  bool trackUnknown() const { return track_unknown_; }
  /// True once the first full update ran.
  bool initialized() const { return initialized_; }

 private:
  Costmap2D master_;
  std::vector<std::unique_ptr<Layer>> layers_;
  Polygon footprint_;
  double inscribed_radius_{0.0};
  double circumscribed_radius_{0.0};
  bool rolling_{false};
  bool track_unknown_{false};
  bool initialized_{false};
  bool force_full_{true};
};

}  // namespace dmsnav::nav
