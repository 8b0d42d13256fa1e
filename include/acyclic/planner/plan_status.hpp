#pragma once
/// @file
/// The outcome of a planning request (as OMPL's PlannerStatus: one vocabulary for the planner,
/// the replanner, the plan file, `acyclic verify` and the CLI).
#include <string>
#include <string_view>

namespace acyclic {

enum class PlanStatus {
  Solved,                 ///< "solved": a complete plan from start to goal
  GuideFailed,            ///< "guide_failed": no guide path (P1) within its limits
  ContactPlanningFailed,  ///< "contact_planning_failed": P2 failed on every guide
  TimeLimit,              ///< "time_limit": the whole planning time limit ran out
  InvalidStart,           ///< "invalid_start": the start violates the conditions
  InvalidGoal,            ///< "invalid_goal": the goal violates the conditions
  Stopped,                ///< "stopped": PlannerOptions::stop fired
};

/// The status's name in files and on the command line ("solved", "guide_failed", ...).
const char* toString(PlanStatus status);
/// The inverse of toString: false (and `status` unchanged) for any other text.
bool parse(std::string_view text, PlanStatus& status);
/// Every name, comma separated (for error messages).
std::string planStatusNames();

}  // namespace acyclic
