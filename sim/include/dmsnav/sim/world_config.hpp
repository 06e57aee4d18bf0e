#pragma once
/// Everything the simulator needs for one episode, filled by the scenario loader (eval) from
/// SPEC 4 YAML. Plain aggregates; defaults are the `turtlebot3_waffle_pi` preset (SPEC 3).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dmsnav/core/geometry.hpp"
#include "dmsnav/core/messages.hpp"

namespace dmsnav::sim {

/// SPEC 3 robot preset. Acceleration limits from Nav2's TurtleBot3 parameters.
struct RobotConfig {
  std::string preset{"turtlebot3_waffle_pi"};
  Pose2D start{};
  double footprint_length_x{0.281};      ///< m
  double footprint_width_y{0.306};       ///< m
  double wheel_separation{0.287};        ///< m
  double wheel_radius{0.033};            ///< m
  double max_linear_velocity{0.26};      ///< m/s
  double max_angular_velocity{1.82};     ///< rad/s
  double max_linear_acceleration{2.5};   ///< m/s^2
  double max_angular_acceleration{3.2};  ///< rad/s^2
  double physics_rate_hz{100.0};
};

struct LidarConfig {
  double rate_hz{5.0};
  int beams{360};
  double range_min{0.2};     ///< m
  double range_max{8.0};     ///< m
  double noise_sigma{0.01};  ///< m
  double height{0.2};        ///< m above the floor; objects lower than this are invisible
};

struct ImuConfig {
  double rate_hz{50.0};
  double orientation_sigma{0.001};  ///< rad
  double gyro_sigma{0.002};         ///< rad/s
  double accel_sigma{0.02};         ///< m/s^2
};

/// Where the odom frame is. kWorld: odometry starts at the robot's true start pose, so the odom
/// frame coincides with the world (map) frame until drift separates them; this is what Gazebo's
/// gazebo_ros_diff_drive reports for the TurtleBot3 simulation the thesis ran (its default
/// odometry_source is the world). kStart: odometry starts at the identity, the odom frame is the
/// start pose, as on a real robot after power-up.
enum class OdomOrigin { kWorld, kStart };

struct OdomConfig {
  double rate_hz{30.0};
  OdomOrigin origin{OdomOrigin::kWorld};
  /// Multiplicative wheel-slip noise per step (fraction of the travelled distance / angle).
  double slip_linear_sigma{0.02};
  double slip_angular_sigma{0.03};
  /// Systematic drift: a small constant yaw-rate bias (rad/s) drawn per episode with this sigma.
  double yaw_bias_sigma{0.002};
};

struct BumperConfig {
  double rate_hz{50.0};
  double size_x{0.010};  ///< m (depth of the contact plate)
  double size_y{0.265};  ///< m (width across the front face)
  double size_z{0.025};  ///< m
};

struct BatteryConfig {
  double initial{100.0};           ///< %
  double idle_consumption{0.005};  ///< %/s
  double drive_consumption{0.05};  ///< %/s per m/s of linear speed
  double rate_hz{1.0};
};

enum class ObjectShape { kBox, kDisc };

/// A real object the robot's map does not contain.
struct ObjectConfig {
  ObjectShape shape{ObjectShape::kBox};
  Vec2 center{};
  Vec2 size{};         ///< box: x, y extent (m)
  double yaw{0.0};     ///< box orientation (rad)
  double radius{0.0};  ///< disc radius (m)
  double height{1.0};  ///< m; below LidarConfig::height it is invisible to the LIDAR
};

enum class PedestrianMode { kPingpong, kLoop, kOnce };
enum class PedestrianModel { kScripted, kSocialForce, kTrajectory };

/// One sample of a recorded trajectory (seconds, metres).
struct TrajectorySample {
  double t{0.0};
  Vec2 position{};
};

struct PedestrianConfig {
  PedestrianModel model{PedestrianModel::kScripted};
  PedestrianMode mode{PedestrianMode::kPingpong};
  std::vector<Vec2> waypoints{};
  double speed{1.0};                           ///< m/s (scripted, social_force desired speed)
  std::optional<double> phase{0.0};            ///< fraction of a cycle at t = 0; nullopt = random
  double radius{0.15};                         ///< m
  std::vector<TrajectorySample> trajectory{};  ///< kTrajectory: time-ordered, offsets applied
};

enum class FaultTarget { kLidar, kImu, kOdom, kPlanner, kRobot };
enum class FaultKind { kDropout, kDeactivate, kTilt };

/// When a fault fires: every given condition must hold at once (SPEC 4 `at`).
struct FaultTrigger {
  std::optional<double> time{};             ///< s, fires at or after this sim time
  std::optional<double> speed_above{};      ///< m/s, true linear speed
  std::optional<double> turn_rate_above{};  ///< rad/s, true |angular speed|
  bool on_collision{false};
};

struct FaultConfig {
  FaultTarget target{FaultTarget::kLidar};
  FaultKind kind{FaultKind::kDropout};
  FaultTrigger at{};
  int restarts_needed{1};  ///< dropout: restart requests before the driver returns; -1 = never
  double roll_deg{0.0};    ///< tilt
  double pitch_deg{0.0};   ///< tilt
  double duration{3.0};    ///< tilt, s
};

struct WorldConfig {
  msg::OccupancyGrid map{};  ///< the true static world (walls); objects come on top
  RobotConfig robot{};
  LidarConfig lidar{};
  ImuConfig imu{};
  OdomConfig odom{};
  BumperConfig bumper{};
  BatteryConfig battery{};
  std::vector<ObjectConfig> objects{};
  std::vector<PedestrianConfig> pedestrians{};
  std::vector<FaultConfig> faults{};
  uint64_t seed{0};
};

}  // namespace dmsnav::sim
