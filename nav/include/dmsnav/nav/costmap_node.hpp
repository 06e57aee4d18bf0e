#pragma once
/// A costmap node (nav2_costmap_2d::Costmap2DROS): the layered costmap updated at
/// update_frequency on the robot's pose in its global frame, published on /<name>/costmap at
/// publish_frequency, with the clear services
///   /<name>/clear_entirely and /<name>/clear_entirely_<name>          (TriggerRequest)
///   /<name>/clear_except_<name>, /<name>/clear_around_<name>          (ClearRegionRequest)

#include <string>

#include "dmsnav/core/executor.hpp"
#include "dmsnav/nav/layer_registry.hpp"
#include "dmsnav/nav/layered_costmap.hpp"
#include "dmsnav/nav/nav_params.hpp"

namespace dmsnav::nav {

/// nav2_msgs/ClearCostmapExceptRegion and AroundRobot requests.
struct ClearRegionRequest {
  double reset_distance{1.0};  ///< m, side of the square around the robot
};

class CostmapNode : public Component {
 public:
  CostmapNode(const CostmapParams& params, Bus& bus, const RobotState& robot,
              const LayerRegistry& registry, ParamReport& report);
  std::string_view name() const override { return params_.name; }
  Duration period() const override { return period_; }
  void tick(Time now) override;

  /// One update now (the tick's work); false when the robot pose is unknown.
  bool update();
  LayeredCostmap& layered() { return layered_; }
  const LayeredCostmap& layered() const { return layered_; }
  const Costmap2D& costmap() const { return layered_.costmap(); }
  Frame frame() const { return params_.global_frame; }
  bool isCurrent() const { return layered_.isCurrent(); }
  /// Robot pose in this costmap's frame.
  std::optional<Pose2D> robotPose() const { return robot_.pose(params_.global_frame); }
  void clearEntirely();
  void clearRegion(double reset_distance, bool except_region);
  const CostmapParams& params() const { return params_; }
  /// Updates done so far.
  int updates() const { return updates_; }

 private:
  void publish(Time now);
  CostmapParams params_;
  Bus& bus_;
  const RobotState& robot_;
  LayeredCostmap layered_;
  Duration period_{};
  Duration publish_period_{};
  Time next_publish_{};
  int updates_{0};
};

}  // namespace dmsnav::nav
