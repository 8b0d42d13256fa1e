#pragma once
// Private (planner): the attempt loop of Planner::solve and Replanner::replan (paper Section
// VI: "replan the guide when P2 fails"), and the helpers both use to fill a plan.
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "acyclic/contact/contact_sequence_planner.hpp"
#include "acyclic/guide/guide_planner.hpp"
#include "acyclic/motion/transition_planner.hpp"
#include "acyclic/planner/planner.hpp"

namespace acyclic::detail {

/// One P2 state as a plan state (limb and obstacle names, contacts, broke/made).
PlanState toPlanState(const RobotDescription& robot, const Scene& scene, const State& state);
/// The plan's header fields: problem name and file, robot (when it has one), seed.
void setPlanHeader(const Problem& problem, Plan& plan);

/// Not solved: where and why (result.message, the failed test with its colliding pair, the
/// limb, the key configuration) into plan.diagnostics; solved: cleared.
void recordDiagnostics(Plan& plan, const PlanResult& result);

/// P2's stage timings (generate, maintain, collision, equilibrium) and counters (intermediate
/// states, Table III outcome counts) into plan.timings / plan.counters.
void recordP2(Plan& plan, const SequenceDiagnostics& p2);

/// The key-configuration repair of one P2 run (key_repair.hpp) within the guide's bounds, seeded
/// by the guide's seed, its candidates checked with `rootValid` (the reachability condition).
void setKeyRepairBounds(KeyRepairParameters& repair, const GuideParameters& guide, RootValidityFn rootValid);

/// What differs between planning from the problem's start and replanning from a state.
struct AttemptSpec {
  RootConfiguration start;  ///< the guide's start
  /// P2 along a guide's key configurations (may adjust `keys`, which are then those P2 used).
  /// Called on the attempt's thread: touches nothing shared.
  std::function<SequenceResult(ContactSequencePlanner& p2, std::vector<RootConfiguration>& keys)> runP2;
  /// Stores an attempt's guide (its path) and P2 result (keys it used) in the plan.
  std::function<void(Plan& plan, const GuideResult& guide, const std::vector<RootConfiguration>& keys,
                     const SequenceResult& p2)>
      store;
  std::string invalidStartContext;  ///< after "invalid start: " for a guide's invalid start
  std::string logContext;           ///< before "guide N" in the log line of a failed P2
  std::string failureContext;       ///< after "of guide N" in the final failure message
  bool p2InvalidStart = true;       ///< a P2 invalid start ends planning (else another guide)
  /// Progress reports (may be empty); called from the attempts' threads, one at a time.
  std::function<void(PlanProgress::Phase, int attempt, PlanStatus, int key, int keys, int states)> report;
  /// Seconds since the request started (the time limit counts from there).
  std::function<double()> elapsed;
};

/// What the attempts add up to.
struct AttemptTotals {
  double guideSeconds = 0, contactSeconds = 0;  ///< contactSeconds includes motionSeconds (P3 runs inside P2)
  double motionSeconds = 0;
  int transitionsPlanned = 0;
  SequenceDiagnostics p2;
};

/// Attempts 0, 1, ... (guideSeed(seed, attempt)) up to max_replans + 1, in rounds of `threads`
/// run in parallel, their results taken in attempt order: the first decisive one ends planning,
/// as a serial run would (the same plan and counters for any thread count). Fills the plan
/// (spec.store) and result.diagnostics; returns the status and the message for the caller's
/// finish().
std::pair<PlanStatus, std::string> runAttempts(const Problem& problem, const PlannerSetup& setup,
                                               const TerminationCondition& stop, const AttemptSpec& spec,
                                               PlanResult& result, AttemptTotals& totals);

}  // namespace acyclic::detail
