#pragma once
/// @file
/// Replanning from a state of an existing plan after scene edits (paper Section VIII,
/// scenario 6: "during execution ... a new plan is computed from the current state").
///
/// A Replanner holds a PlannerSetup (planner.hpp: the limb volumes W^k and the sample
/// databases, loaded once by Planner::prepare) and uses it for every replan of the session:
/// they depend on the robot only, not on the scene, so an edit never invalidates them; the
/// first plan can use the same set-up (Planner::solve(problem, setup)). The scene is the
/// problem's (`problem.scene`, immutable and shared): after an edit the caller gives the problem
/// the edited scene, `problem.scene = edited(*problem.scene, operations)` (scene_edit.hpp; the
/// Replanner refers to the problem, so it sees the new scene); every replan builds its own
/// reachability checker and contact planner over the scene as it is then.
///
/// replan(current, k):
///  1. keeps states 0..k of `current` unchanged (the executed prefix, copied as they are);
///  2. rebuilds state k as a P2 state: its contacts (obstacles looked up by name in the edited
///     scene), the FIFO queues replayed from the prefix's broke/made fields (the initial
///     queue in limb order), and checks it is still valid in the edited scene (collision,
///     equilibrium with the problem's threshold): otherwise `invalid_start`;
///  3. plans a new guide (P1) from state k's root to the goal, then continues the contact
///     sequence (Algorithm 1, ContactSequencePlanner::interpolate) from state k along it; when
///     P2 fails another guide is planned (seeds guideSeed(seed, attempt)), at most max_replans
///     times and within time_limit, as Planner::solve does;
///  4. the plan's states are the prefix then the new states; its guide is the old guide up to
///     state k followed by the new one, so verifyPlan checks the whole plan as usual (against
///     the edited scene); counters `replanned_from_state` (k) and the new part's outcome
///     counts; timings of the replan only.
/// Deterministic: same problem, plan, state and seed → the same plan (apart from timings).
#include <memory>

#include "acyclic/core/error.hpp"
#include "acyclic/planner/plan.hpp"
#include "acyclic/planner/planner.hpp"
#include "acyclic/planner/problem.hpp"

namespace acyclic {

/// The state index of `current` at which `edit` applies: edit.atState, or the first state whose
/// root x is >= edit.atX. @return -1 when the plan has no such state.
int editState(const ProblemEdit& edit, const Plan& current);

class Replanner {
 public:
  /// Prepares the set-up of `problem` (Planner(options).prepare). The problem must outlive the
  /// replanner; its scene may be edited between calls.
  explicit Replanner(const Problem& problem, PlannerOptions options = {});
  /// Uses an existing set-up (e.g. the one the first plan was solved with).
  /// @throws InputError when it does not fit the problem (PlannerSetup::fits).
  Replanner(const Problem& problem, std::shared_ptr<const PlannerSetup> setup, PlannerOptions options = {});
  ~Replanner();
  Replanner(const Replanner&) = delete;
  Replanner& operator=(const Replanner&) = delete;

  /// Replans from state `state` of `current` to the problem's goal in the scene as it is now.
  /// Planning failures are statuses (invalid_start when state k is no longer valid or one of its
  /// contacts lost its obstacle). @throws InputError when `state` is not a state of `current` or
  /// the plan is for another robot.
  PlanResult replan(const Plan& current, int state) const;

  /// Seconds the set-up took to load or build (once).
  double setupSeconds() const;
  const PlannerSetup& setup() const;

 private:
  struct Data;
  const Problem& problem_;
  PlannerOptions options_;
  std::unique_ptr<Data> d_;
};

}  // namespace acyclic
