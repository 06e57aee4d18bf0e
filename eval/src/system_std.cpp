#include <optional>

#include "dmsnav/eval/system_registry.hpp"
#include "dmsnav/nav/nav_params.hpp"
#include "dmsnav/nav/nav_stack.hpp"
#include "dmsnav/nav/navigate_to_pose_client.hpp"
#include "replay_trees.hpp"
#include "std_stack_options.hpp"

namespace dmsnav::eval {
namespace {

/// `std` (SPEC 5): Nav2's stack and default tree, nothing else; the controller drives /cmd_vel
/// directly (no velocity mux). The goal goes out through the NavigateToPose action on the bus.
class StdSystem : public EpisodeSystem {
 public:
  StdSystem(const SystemSetup& setup, nav::NavStackOptions options)
      : stack_(options, setup.bus, setup.executor),
        client_(setup.bus),
        trees_(setup.bus, {{"navigator", &stack_.navigatorTree()}}) {}
  void start(const std::optional<Pose2D>& goal) override {
    if (goal) client_.sendGoal(*goal);
  }
  SystemStatus status() const override { return statusOf(client_); }
  std::map<std::string, int> recoveries() const override { return stack_.recoveryCounts(); }

 private:
  nav::NavStack stack_;
  nav::NavigateToPoseClient client_;
  BehaviorTreesOffer trees_;  // for a replay's recorder
};

}  // namespace

void registerStdSystem(SystemRegistry& registry) {
  registry.add(
      {"std", "the Nav2-equivalent stack with Nav2's default tree (SPEC 5, 6)", {}, {}},
      [](const SystemSetup& setup,
         const SystemRegistry& systems) -> std::unique_ptr<EpisodeSystem> {
        nav::NavStackOptions options = stdStackOptions(setup);
        options.direct_cmd_vel = true;  // no supervisor, no mux
        options.extra_sections = foreignSections(systems, {});
        return std::make_unique<StdSystem>(setup, std::move(options));
      },
      [](const std::filesystem::path& file, const SystemRegistry& systems) {
        nav::NavParamsOptions options;
        options.extra_sections = foreignSections(systems, {});
        return nav::loadNavParams(file, options).unsupported;
      });
}

}  // namespace dmsnav::eval
