#pragma once
/// Scenario files (SPEC 4): strict YAML to a Scenario. Paths inside are relative to the file.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "dmsnav/core/yaml.hpp"
#include "dmsnav/sim/world_config.hpp"

namespace dmsnav::eval {

/// An open-loop velocity segment: hold (v, w) until sim time `until`.
struct DriveSegment {
  double until{0.0};  ///< s
  double v{0.0};      ///< m/s
  double w{0.0};      ///< rad/s
};

/// A pose that is either given or drawn from the seed (SPEC 4 `random`).
struct PoseSpec {
  bool random{false};
  Pose2D pose{};
};

struct RandomPosesConfig {
  double clearance{0.4};     ///< m from any occupied cell
  double min_distance{2.0};  ///< m between start and goal
};

/// One SPEC 10.2 expectation; `argument` holds e.g. the sensor of `restarted: lidar`.
struct Expectation {
  std::string name{};
  std::string argument{};
};

struct Scenario {
  std::string name{};
  std::filesystem::path file{};      ///< the scenario file (absolute)
  std::filesystem::path map_file{};  ///< map_server YAML (absolute)
  sim::WorldConfig world{};          ///< map, robot, objects, pedestrians, faults, battery
  PoseSpec start{};
  std::optional<PoseSpec> goal{};
  RandomPosesConfig random_poses{};
  double time_limit{120.0};  ///< s
  bool end_on_collision{true};
  std::vector<Expectation> expectations{};
  std::vector<DriveSegment> drive{};
  std::string localization{"amcl"};  ///< amcl | odometry (mapping, ground_truth: not implemented)
  std::filesystem::path params_file{};  ///< Nav2-style overrides (absolute; empty = none)
  std::filesystem::path tree_file{};    ///< navigator tree (absolute; empty = default)
  /// Test-only: the episode throws (`throw`) or aborts the process (`abort`) at `crash_at` s, so
  /// campaign tests can prove a crashing episode is recorded as `error`.
  std::optional<double> crash_at{};
  std::string crash_kind{};
};

/// Loads and validates a scenario file; InputError with file, line and field on bad input.
Scenario loadScenarioFile(const std::filesystem::path& file);
/// The same from an already parsed (and possibly modified, e.g. by a suite's `vary`) document;
/// `file` is used for messages and to resolve relative paths.
Scenario loadScenarioYaml(const YamlNode& root, const std::filesystem::path& file);

}  // namespace dmsnav::eval
