#pragma once
/// The deterministic executor of SPEC 2.1: components run at their own rates on simulated time.
/// Ticks due at the same instant run in (priority, registration) order. No threads, no wall
/// clock: the same components and seed give the same sequence of ticks, bit for bit.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "dmsnav/core/bus.hpp"
#include "dmsnav/core/time.hpp"

namespace dmsnav {

/// A unit of behaviour with a rate (a ROS node's timer). It talks to others only via the Bus.
class Component {
 public:
  virtual ~Component() = default;
  virtual std::string_view name() const = 0;
  /// Time between ticks; must be positive.
  virtual Duration period() const = 0;
  /// Called at every multiple of period() (plus the offset given at registration).
  virtual void tick(Time now) = 0;
};

class Executor {
 public:
  explicit Executor(Bus& bus) : bus_(bus) {}

  /// Registers a component the caller keeps alive. Lower `priority` runs first at equal times.
  /// The first tick is at now() + offset.
  void add(Component& component, int priority = 0, Duration offset = {});
  /// Registers and owns a component.
  template <typename C>
  C& own(std::unique_ptr<C> component, int priority = 0, Duration offset = {}) {
    C& ref = *component;
    owned_.push_back(std::move(component));
    add(ref, priority, offset);
    return ref;
  }

  Time now() const { return bus_.now(); }
  /// Runs every tick due at or before `until`, then sets the clock to `until`.
  void runUntil(Time until);
  /// Runs for `span` of simulated time.
  void runFor(Duration span) { runUntil(now() + span); }
  Bus& bus() { return bus_; }

 private:
  struct Entry {
    Component* component{nullptr};
    int priority{0};
    std::size_t order{0};
    Time next{};
  };
  Bus& bus_;
  std::vector<Entry> entries_;
  std::vector<std::unique_ptr<Component>> owned_;
};

}  // namespace dmsnav
