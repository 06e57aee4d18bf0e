#pragma once
// How an episode's end and its expectations become one SPEC 10.1 outcome. Private to eval.

#include "dmsnav/eval/episode.hpp"

namespace dmsnav::eval {

/// Why the runner stopped stepping.
enum class EndReason {
  kGoalReached,  ///< the navigator succeeded (std) or the true pose reached the goal (none)
  kCollision,    ///< a contact with end_on_collision
  kAborted,      ///< the navigator gave up
  kErrorState,   ///< a supervisor declared its error state
  kTimeLimit,    ///< time_limit of simulated time passed
  kFinished,     ///< `none`: the drive segments are over
};

/// collision, aborted and error_state are what ended the episode, whatever the expectations;
/// at the time limit a goal that had to be reached makes it a timeout; otherwise the episode is
/// a success exactly when every expectation held, and failed when one did not.
Outcome decideOutcome(EndReason reason, bool reach_goal_expected, bool goal_reached,
                      bool all_expectations_held);

}  // namespace dmsnav::eval
