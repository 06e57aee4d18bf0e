#pragma once
// Runs items in forked child processes, at most `jobs` at a time, one child per item. A child
// hands back one line of text over a pipe; a child that crashes (a signal), exits non-zero or
// says nothing is reported as a failure with a message, and the pool goes on.
//
// One fresh child per episode (rather than long-lived workers) costs a fork (well under a
// millisecond with copy-on-write) and buys two properties: no state can leak from one episode into
// the next, so results cannot depend on which worker ran what, and a crash takes down exactly one
// episode.

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

namespace dmsnav::eval {

struct WorkerReport {
  std::size_t item{0};
  bool ok{false};
  std::string line{};     ///< the child's line (without newline) when ok
  std::string failure{};  ///< what went wrong otherwise
};

struct WorkerPoolOptions {
  int jobs{1};
  /// A child running longer than this (wall seconds) is killed and reported; 0 = no limit.
  unsigned wall_limit_s{0};
  /// Called about every `tick_s` wall seconds while children run (progress lines).
  std::function<void()> tick{};
  double tick_s{0.25};
};

/// Runs `work(item)` in a child for every item; `done` is called in the parent, in finish order.
/// `work` may throw: the exception's message becomes the failure.
void runForked(const std::vector<std::size_t>& items,
               const std::function<std::string(std::size_t)>& work,
               const std::function<void(const WorkerReport&)>& done,
               const WorkerPoolOptions& options);

/// The number of online processors (at least 1).
int onlineCores();

}  // namespace dmsnav::eval
