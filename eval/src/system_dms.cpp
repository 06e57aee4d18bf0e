#include <optional>
#include <stdexcept>

#include "dmsnav/core/error.hpp"
#include "dmsnav/dynamic/dynamic_names.hpp"
#include "dmsnav/dynamic/dynamic_obstacle_layer.hpp"
#include "dmsnav/dynamic/dynamic_overlay.hpp"
#include "dmsnav/dynamic/dynamic_pipeline.hpp"
#include "dmsnav/eval/system_registry.hpp"
#include "dmsnav/nav/costmap_node.hpp"
#include "dmsnav/nav/layer_registry.hpp"
#include "dmsnav/nav/nav_params.hpp"
#include "dmsnav/nav/nav_stack.hpp"
#include "dmsnav/supervisor/supervisor.hpp"
#include "dmsnav/supervisor/supervisor_params.hpp"
#include "replay_trees.hpp"
#include "std_stack_options.hpp"

namespace dmsnav::eval {
namespace {

/// The sections dms reads beyond Nav2's: the detector's, the tracker's and the supervisor's.
std::vector<std::string> dmsSections() {
  std::vector<std::string> out;
  for (const nav::ExtraSection& s : dynamic::dynamicExtraSections()) out.push_back(s.name);
  for (const nav::ExtraSection& s : supervisor::supervisorExtraSections()) out.push_back(s.name);
  return out;
}

nav::LayerRegistry dmsLayers() {
  nav::LayerRegistry layers = nav::LayerRegistry::withBuiltins();
  dynamic::registerDynamicObstacleLayer(layers);
  return layers;
}

std::vector<std::pair<std::string, std::string>> dmsOverlays() {
  return {{dynamic::kDynamicOverlayName, dynamic::kDynamicOverlayYaml}};
}

/// dms's own sections of a loaded parameter file, read strictly.
struct DmsParams {
  dynamic::DynamicPipelineParams dynamic{};
  supervisor::SupervisorParams supervisor{};
};

DmsParams readDmsParams(const nav::NavParams& params, nav::ParamReport& report) {
  DmsParams out;
  out.dynamic = dynamic::readDynamicPipelineParams(params.extra_sections, report);
  const auto it = params.extra_sections.find(supervisor::kSupervisorSection);
  out.supervisor = supervisor::readSupervisorParams(
      it == params.extra_sections.end() ? std::vector<YamlNode>{} : it->second, report);
  return out;
}

supervisor::SupervisorOptions supervisorOptions(const DmsParams& params) {
  supervisor::SupervisorOptions options;
  options.params = params.supervisor;
  return options;
}

/// `dms` (SPEC 5, 8, 9): `std`'s stack with the dynamic-obstacle system in its local costmap
/// and the supervisor beside it. The controller publishes only /cmd_vel_nav; the supervisor's
/// velocity mux owns /cmd_vel. The supervisor holds the goal: it sends it over the
/// NavigateToPose action, cancels, resumes and re-sends it, so the episode asks it (not the
/// navigator) how the mission stands.
class DmsSystem : public EpisodeSystem {
 public:
  DmsSystem(const SystemSetup& setup, nav::NavStackOptions options)
      : layers_(dmsLayers()),
        stack_(withLayers(std::move(options), layers_), setup.bus, setup.executor),
        params_(readDmsParams(stack_.params(), report_)),
        pipeline_(setup.bus, params_.dynamic),
        supervisor_(setup.bus, setup.executor, supervisorOptions(params_)),
        trees_(setup.bus,
               {{"navigator", &stack_.navigatorTree()}, {"supervisor", &supervisor_.tree()}}) {
    publishLayerGrids();
  }

  void start(const std::optional<Pose2D>& goal) override { supervisor_.start(goal); }

  SystemStatus status() const override {
    switch (supervisor_.status().state) {
      case supervisor::SupervisorState::kIdle:
        return SystemStatus::kIdle;
      case supervisor::SupervisorState::kNavigating:
      case supervisor::SupervisorState::kErrorState:  // the runner ends it from the event
        return SystemStatus::kRunning;
      case supervisor::SupervisorState::kGoalReached:
        return SystemStatus::kGoalReached;
      case supervisor::SupervisorState::kGoalRefused:
        return SystemStatus::kCancelled;
      case supervisor::SupervisorState::kAborted:
        return SystemStatus::kAborted;
    }
    return SystemStatus::kIdle;
  }

  std::map<std::string, int> recoveries() const override { return stack_.recoveryCounts(); }

 private:
  /// Asks the local costmap for the detector's input (a layer's own grid, voxel_layer's by
  /// default, so the Gaussians never feed back) and, for replays, the dynamic layer's grid when a
  /// user's parameters kept it.
  void publishLayerGrids() {
    nav::CostmapNode& local = stack_.localCostmap();
    const std::string& name = local.params().name;
    const std::string& input = params_.dynamic.detector.costmap_topic;
    bool input_found = false;
    for (const nav::LayerConfig& layer : local.params().plugins) {
      if (nav::CostmapNode::layerGridTopic(name, layer.name) == input) {
        try {
          local.publishLayerGrid(layer.name);
        } catch (const std::invalid_argument& e) {
          throw InputError("", 0, std::string(dynamic::kDetectorSection) + ".costmap_topic",
                           "the grid of a layer that keeps one", e.what());
        }
        input_found = true;
      }
      if (layer.name == dynamic::kDynamicLayerName) local.publishLayerGrid(layer.name);
    }
    // A topic of the local costmap's layer-grid form that names no layer would leave the detector
    // reading nothing: dms without its dynamic-obstacle system.
    const std::string prefix = "/" + name + "/";
    if (!input_found && input.rfind(prefix, 0) == 0 && input != prefix + "costmap") {
      throw InputError("", 0, std::string(dynamic::kDetectorSection) + ".costmap_topic",
                       "/" + name + "/<layer>/costmap of a layer in " + name + ".plugins",
                       "'" + input + "'");
    }
  }

  static nav::NavStackOptions withLayers(nav::NavStackOptions options,
                                         const nav::LayerRegistry& layers) {
    options.layer_registry = &layers;
    return options;
  }

  nav::LayerRegistry layers_;  // outlives the stack that builds layers from it
  nav::NavStack stack_;
  nav::ParamReport report_;  // keys dms's sections do not implement (validate lists them)
  DmsParams params_;
  dynamic::DynamicPipeline pipeline_;
  supervisor::Supervisor supervisor_;
  BehaviorTreesOffer trees_;  // for a replay's recorder
};

}  // namespace

void registerDmsSystem(SystemRegistry& registry) {
  registry.add(
      {"dms",
       "std + the dynamic-obstacle system in the local costmap (SPEC 9) + the "
       "supervisor tree and velocity mux (SPEC 8)",
       {},
       dmsSections()},
      [](const SystemSetup& setup,
         const SystemRegistry& systems) -> std::unique_ptr<EpisodeSystem> {
        nav::NavStackOptions options = stdStackOptions(setup);
        options.direct_cmd_vel = false;  // the supervisor's mux owns /cmd_vel
        options.params_overlays = dmsOverlays();
        options.extra_sections = foreignSections(systems, dmsSections());
        return std::make_unique<DmsSystem>(setup, std::move(options));
      },
      [](const std::filesystem::path& file, const SystemRegistry& systems) {
        const nav::LayerRegistry layers = dmsLayers();
        nav::NavParamsOptions options;
        options.registry = &layers;
        options.overlays = dmsOverlays();
        options.extra_sections = foreignSections(systems, dmsSections());
        nav::NavParams params = nav::loadNavParams(file, options);
        nav::ParamReport report;
        readDmsParams(params, report);
        for (std::string& key : report.unsupported) {
          params.unsupported.push_back(std::move(key));
        }
        return params.unsupported;
      });
}

}  // namespace dmsnav::eval
