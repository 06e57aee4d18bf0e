#include "dmsnav/nav/layered_costmap.hpp"

#include <sstream>
#include <stdexcept>

namespace dmsnav::nav {

namespace {

std::string describe(const Bounds& b) {
  std::ostringstream out;
  out << "[(" << b.min_x << ", " << b.min_y << ") .. (" << b.max_x << ", " << b.max_y << ")]";
  return out.str();
}

}  // namespace

LayeredCostmap::LayeredCostmap(bool rolling_window, bool track_unknown)
    : rolling_(rolling_window), track_unknown_(track_unknown) {
  master_.setDefaultValue(track_unknown ? msg::kNoInformation : msg::kFreeSpace);
}

void LayeredCostmap::addLayer(std::unique_ptr<Layer> layer) {
  layer->matchSize(master_);
  layers_.push_back(std::move(layer));
}

Layer* LayeredCostmap::findLayer(const std::string& name) {
  for (auto& l : layers_) {
    if (l->name() == name) return l.get();
  }
  return nullptr;
}

void LayeredCostmap::resizeMap(int size_x, int size_y, double resolution, Vec2 origin) {
  master_.resize(size_x, size_y, resolution, origin);
  for (auto& l : layers_) l->matchSize(master_);
  force_full_ = true;
}

CellWindow LayeredCostmap::updateMap(const Pose2D& robot) {
  if (rolling_) {
    master_.updateOrigin(
        {robot.x - master_.sizeMetersX() / 2.0, robot.y - master_.sizeMetersY() / 2.0});
  }
  Bounds bounds;
  if (force_full_) {
    bounds.touch(master_.origin().x, master_.origin().y);
    bounds.touch(master_.origin().x + master_.sizeMetersX(),
                 master_.origin().y + master_.sizeMetersY());
    force_full_ = false;
  }
  for (auto& layer : layers_) {
    if (!layer->enabled()) continue;
    const Bounds before = bounds;
    bounds = layer->updateBounds(robot, bounds);
    if (!bounds.contains(before)) {
      // Nav2 logs "Illegal bounds change ... The offending layer is X"; a shrinking layer is a
      // plugin bug, so it is an error here.
      throw std::logic_error("costmap layer '" + layer->name() +
                             "' shrank the update bounds from " + describe(before) + " to " +
                             describe(bounds));
    }
  }
  initialized_ = true;
  if (bounds.empty() || master_.sizeX() == 0) return {};
  const Cell lo = master_.worldToMapEnforceBounds({bounds.min_x, bounds.min_y});
  const Cell hi = master_.worldToMapEnforceBounds({bounds.max_x, bounds.max_y});
  const CellWindow window{lo.x, lo.y, hi.x + 1, hi.y + 1};
  if (window.empty()) return window;
  master_.resetMap(window.min_x, window.min_y, window.max_x, window.max_y);
  for (auto& layer : layers_) {
    if (layer->enabled()) layer->updateCosts(master_, window);
  }
  return window;
}

bool LayeredCostmap::isCurrent() const {
  for (const auto& l : layers_) {
    if (l->enabled() && !l->isCurrent()) return false;
  }
  return true;
}

void LayeredCostmap::resetLayers() {
  master_.resetAll();
  for (auto& l : layers_) l->reset();
  force_full_ = true;
}

void LayeredCostmap::clearAroundRobot(const Pose2D& robot, double reset_distance, bool invert) {
  Bounds box;
  box.touch(robot.x - reset_distance / 2.0, robot.y - reset_distance / 2.0);
  box.touch(robot.x + reset_distance / 2.0, robot.y + reset_distance / 2.0);
  for (auto& l : layers_) {
    if (l->isClearable()) l->clearArea(box, invert);
  }
  force_full_ = true;
}

void LayeredCostmap::setFootprint(const Polygon& footprint) {
  footprint_ = footprint;
  inscribed_radius_ = ::dmsnav::inscribedRadius(footprint);
  circumscribed_radius_ = ::dmsnav::circumscribedRadius(footprint);
  for (auto& l : layers_) l->onFootprintChanged();
}

}  // namespace dmsnav::nav
