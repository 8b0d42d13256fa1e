#pragma once
/// @file
/// Independent re-check of a contact plan (`acyclic verify`). It shares no acceptance logic
/// with the planner: it recomputes FK, collisions, contact placement on the scene and the
/// equilibrium LP from scratch (with the CLP backend, the planner's default being the dense
/// simplex) and checks the invariants of paper Section II:
///  - every state within joint limits, collision-free with the scene and with itself; the
///    effector of a contact (its link's geometry) is tested against every obstacle but the
///    one supporting the contact, the rest of the robot against all;
///  - every contact on a usable scene surface within tolerance, aligned with its normal, the
///    effector's FK matching the contact placement, every sole corner supported;
///  - every state in static equilibrium with r >= the problem's robustness threshold;
///  - between consecutive states at most one contact broken and one created (the same limb may
///    do both), maintained contacts unmoved, and the broke/made fields telling the truth;
///  - the root continuous along the guide, from the start to the goal;
///  - the motion (Plan::motion, when there is one): one transition per pair of consecutive
///    states, joining their configurations; every sample within joint limits, its held
///    contacts on their patches, collision-free under their contact zones (and the moving
///    limb's own during a lift or a landing), in robust static equilibrium on them; no point of
///    the robot's geometry moving more than VerifyOptions::motionStep between two samples and
///    every joint within its velocity limit.
#include <string>
#include <vector>

#include "acyclic/core/error.hpp"
#include "acyclic/planner/plan.hpp"
#include "acyclic/planner/problem.hpp"

namespace acyclic {

struct VerifyOptions {
  double contactTolerance = 1e-3;  ///< m: contact point to surface, FK to placement, sole corners
  double normalTolerance = 1.0;    ///< degrees: contact normal vs surface normal vs effector normal
  /// Degrees: a sole corner's supporting triangle normal vs the contact normal. The contact
  /// model's own bound (ContactParameters::supportAngle, docs/contact-generation.md): a sole
  /// may rest across a crease of a real mesh (a cabin floor of a few facets) as long as every
  /// corner is on the surface (contactTolerance) and its triangle is within this angle.
  double supportAngle = 5.0;
  double limitTolerance = 1e-6;        ///< rad or m beyond a joint limit
  double rootTolerance = 1e-3;         ///< weighted distance: root to the guide, first to start, last to goal
  double equilibriumTolerance = 1e-6;  ///< N below the robustness threshold still accepted
  /// m: the largest displacement of a point of the robot's collision geometry between two
  /// consecutive motion samples (bounded per body by |o1 - o0| + angle(R0, R1) r_b, r_b the
  /// largest distance of the body's geometry from its origin).
  double motionStep = 0.01;
};

struct Violation {
  int state = -1;     ///< state index (-1: the plan as a whole)
  std::string check;  ///< "limits", "collision", "self-collision", "contact", "equilibrium", "transition", "root",
                      ///< "plan", "motion"
  std::string message;
};

struct VerifyReport {
  /// Every violation of the states; of the motion's (check "motion"), the first
  /// kMaxMotionListed, then one line with the count of the others.
  std::vector<Violation> violations;
  int statesChecked = 0;
  int motionSamples = 0;      ///< samples of the plan's motion (0: none)
  double motionDuration = 0;  ///< s
  int motionViolations = 0;   ///< all of them, listed or not
  static constexpr int kMaxMotionListed = 20;
  bool ok() const { return violations.empty(); }
  /// Violations in all: the states' and every motion violation, listed or not.
  std::size_t count() const {
    std::size_t n = static_cast<std::size_t>(motionViolations);
    for (const Violation& v : violations) n += v.check != "motion";
    return n;
  }
};

/// Checks `plan` against `problem`. Never throws on a bad plan (every problem is a violation);
/// throws InputError only when the plan cannot be related to the problem at all (another robot).
VerifyReport verifyPlan(const Problem& problem, const Plan& plan, const VerifyOptions& options = {});

}  // namespace acyclic
