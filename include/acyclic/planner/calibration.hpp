#pragma once
/// @file
/// Calibration of the scaling s of the reachability condition (paper Section IV, eq. 5 and
/// Table I). Root configurations are drawn uniformly over the problem's root bounds (position
/// box, roll/pitch/yaw box; extra root joints at the start's values), with a seeded Rng. For
/// each one:
///  - the ground truth, once: is a contact configuration actually generated there? The robot
///    is put in its reference posture at the root; the trunk (every geometry outside the
///    planned limbs) must be collision-free, and the contact generator (GenerateContact,
///    contact/contact_generator.hpp, with the problem's epsilon, friction and heuristics) must
///    produce a contact that passes its kinematic, support and collision tests for every
///    required limb (problem.requiredLimbs), or for at least one planned limb when none is
///    required: the same "all required / any one" rule as eq. 5. Limbs are placed one after
///    the other in limb order, each with the previous contacts in the configuration (so two
///    feet cannot take the same spot). The generator's equilibrium test is neutralised (a
///    virtual support under the COM is passed as the other contacts): eq. 5 is a geometric
///    condition and one foot alone never balances a biped; whether the generated configuration is also in
///    robust static equilibrium is counted apart (CalibrationResult::inEquilibrium).
///  - for every s: the reachability condition with W0 scaled by s (the problem's reachability
///    request otherwise).
/// Then, as defined in the paper: sensitivity(s) = share of the configurations in C_reach(s)
/// for which a contact configuration is generated; specificity(s) = share of the
/// configurations outside C_reach(s) for which none is generated. The counts are kept so the
/// shares can be re-derived (and C_reach(s) shrinks as s grows, the W0 boxes only growing).
#include <cstdint>
#include <string>
#include <vector>

#include "acyclic/contact/contact_generator.hpp"
#include "acyclic/core/error.hpp"
#include "acyclic/planner/planner.hpp"
#include "acyclic/planner/problem.hpp"

namespace acyclic {

struct CalibrationOptions {
  std::vector<double> scales{1.0, 1.1, 1.15, 1.2, 1.25, 1.5};  ///< values of s (paper Table I), each >= 1
  int samples = 10000;                                         ///< root configurations (paper: 10^4)
  std::uint64_t seed = 0;
  bool progress = false;   ///< core Progress on a terminal
  PlannerOptions planner;  ///< ROM and sample caches, database seed (as the planner's)
};

struct CalibrationRow {
  double scale = 1;
  long inReach = 0;           ///< samples satisfying eq. 5 with this s
  long generatedInReach = 0;  ///< ... for which a contact configuration is generated
  long outOfReach = 0;        ///< samples not satisfying it
  long noneOutOfReach = 0;    ///< ... for which none is generated
  /// Outside C_reach(s) but generated, by the first reason eq. 5 failed: W0 scaled by s hits
  /// the scene / the limb volumes miss (what to look at when the specificity at s = 1 is < 1).
  long generatedTrunkCollision = 0, generatedNoLimbTouch = 0;
  /// Inside C_reach(s) but none generated, by why the ground truth failed (what to look at when
  /// the sensitivity is < 1): the trunk collides, or the generator's furthest outcome for the
  /// limb that failed (the first required limb that failed; with no required limb, the furthest
  /// over the planned limbs): no candidates, kinematic (normal too far, IK, limits), unsupported
  /// sole, collision. `success` and `equilibrium` stay 0 (the equilibrium test is neutralised).
  long missedTrunkCollision = 0;
  ContactOutcomeCounts missed;
  double sensitivity() const { return inReach ? static_cast<double>(generatedInReach) / inReach : 0.0; }
  double specificity() const { return outOfReach ? static_cast<double>(noneOutOfReach) / outOfReach : 0.0; }
};

struct CalibrationResult {
  std::string problem;
  int samples = 0;
  std::uint64_t seed = 0;
  long generated = 0;        ///< samples for which a contact configuration is generated (any s)
  long trunkCollisions = 0;  ///< samples rejected by the ground truth because the trunk collides
  long inEquilibrium = 0;    ///< generated ones whose contact configuration is also in robust static equilibrium
  std::vector<CalibrationRow> rows;  ///< one per scale, in the order given
  double seconds = 0;                ///< wall time, set-up included
};

/// Runs the calibration. @throws InputError naming `scales` (a value < 1 or not finite) or
/// `samples` (< 1).
CalibrationResult calibrate(const Problem& problem, const CalibrationOptions& options = {});

}  // namespace acyclic
