#include "dmsnav/core/random.hpp"
#include "dmsnav/nav/nav_stack.hpp"
#include "episode_system.hpp"

namespace dmsnav::eval {
namespace {

/// The stack's random stream, independent of the simulator's and the random poses'.
constexpr uint64_t kLocalizationStream = 0x6c6f63616c;  // "local"

class StdSystem : public EpisodeSystem {
 public:
  StdSystem(const Scenario& scenario, uint64_t seed, Bus& bus, Executor& executor)
      : stack_(options(scenario, seed), bus, executor) {}
  void start(const std::optional<Pose2D>& goal) override {
    if (goal) stack_.navigateToPose(*goal);
  }
  SystemStatus status() const override {
    switch (stack_.status()) {
      case nav::NavStatus::kIdle:
        return SystemStatus::kIdle;
      case nav::NavStatus::kRunning:
        return SystemStatus::kRunning;
      case nav::NavStatus::kSucceeded:
        return SystemStatus::kGoalReached;
      case nav::NavStatus::kAborted:
        return SystemStatus::kAborted;
      case nav::NavStatus::kCanceled:
        return SystemStatus::kCancelled;
    }
    return SystemStatus::kIdle;
  }
  std::map<std::string, int> recoveries() const override { return stack_.recoveryCounts(); }

 private:
  static nav::NavStackOptions options(const Scenario& scenario, uint64_t seed) {
    nav::NavStackOptions out;
    out.params_file = scenario.params_file;
    out.tree_file = scenario.tree_file;
    out.direct_cmd_vel = true;  // no supervisor: the controller drives /cmd_vel (SPEC 5)
    out.localization = scenario.localization == "odometry" ? nav::LocalizationMode::kOdometry
                                                           : nav::LocalizationMode::kAmcl;
    out.seed = deriveSeed(seed, kLocalizationStream);
    return out;
  }
  nav::NavStack stack_;
};

}  // namespace

std::unique_ptr<EpisodeSystem> makeStdSystem(const Scenario& scenario, uint64_t seed, Bus& bus,
                                             Executor& executor) {
  return std::make_unique<StdSystem>(scenario, seed, bus, executor);
}

}  // namespace dmsnav::eval
