#include "dmsnav/core/executor.hpp"

#include "dmsnav/core/error.hpp"

namespace dmsnav {

void Executor::add(Component& component, int priority, Duration offset) {
  DMSNAV_ASSERT(component.period().ns > 0);
  DMSNAV_ASSERT(offset.ns >= 0);
  entries_.push_back({&component, priority, entries_.size(), now() + offset});
}

void Executor::runUntil(Time until) {
  while (true) {
    // A linear scan: an episode has a few dozen components, and it keeps the order obvious.
    Entry* due = nullptr;
    for (Entry& e : entries_) {
      if (e.next > until) continue;
      if (due == nullptr || e.next < due->next ||
          (e.next == due->next &&
           (e.priority < due->priority || (e.priority == due->priority && e.order < due->order)))) {
        due = &e;
      }
    }
    if (due == nullptr) break;
    bus_.setNow(due->next);
    due->next = due->next + due->component->period();
    due->component->tick(bus_.now());
  }
  if (until > bus_.now()) bus_.setNow(until);
}

}  // namespace dmsnav
