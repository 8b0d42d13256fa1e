#pragma once
/// @file
/// A contact plan (paper Section II): the sequence of whole-body states the planner returns,
/// each in static equilibrium, with at most one contact broken and one created between
/// consecutive states, plus the guide path it followed. Written as JSON by io/plan_io.hpp
/// (format: docs/plan-format.md) and re-checked by verifyPlan (planner/verify.hpp).
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "acyclic/guide/root_path.hpp"
#include "acyclic/motion/motion.hpp"
#include "acyclic/planner/plan_status.hpp"
#include "acyclic/reachability/root_configuration.hpp"

namespace acyclic {

/// One active contact of a state (multicontact-api: a ContactPatch of the phase).
struct PlanContact {
  std::string limb;                   ///< limb name (multicontact-api: effector name)
  Iso3 placement = Iso3::Identity();  ///< contact frame in world: origin = contact point, z = surface normal
  Vec3 normal = Vec3::UnitZ();        ///< outward normal of the supporting surface, world
  double friction = 0.5;              ///< mu
  std::string obstacle;               ///< supporting obstacle name ("" when unknown)
};

/// One whole-body state (multicontact-api: a ContactPhase with q_init, c_init, contact_patches).
struct PlanState {
  RootConfiguration root;  ///< root placement + extra root joints
  VecX q;                  ///< full configuration, robot model layout
  Vec3 com = Vec3::Zero();
  double b0 = 0;          ///< robustness of LP (10) [N], unit generators
  double robustness = 0;  ///< r = k b0 [N], what the threshold is compared with
  std::vector<PlanContact> contacts;
  /// Limb that broke / made a contact coming from the previous state ("" for none; both
  /// empty for state 0).
  std::string broke, made;
};

struct Plan {
  std::string problem;      ///< problem name
  std::string problemFile;  ///< as given to the planner
  std::string robot;        ///< robot name
  std::uint64_t seed = 0;
  PlanStatus status = PlanStatus::Solved;  ///< written as toString(status)
  std::vector<PlanState> states;
  RootPath guide;                                    ///< the guide path followed (P1)
  std::vector<RootConfiguration> keyConfigurations;  ///< its discretisation
  /// P3 (ProblemParameters::motion): the whole-body motion through every transition; empty
  /// when motion is off or the plan is not solved.
  Motion motion;
  std::map<std::string, double> timings;   ///< seconds per stage: the only non-deterministic part
  std::map<std::string, double> counters;  ///< outcome counts (Table III) and sizes
  /// Not solved: where and why, one line each ("message"; "reason": the failed test with its
  /// colliding pair, IK residual or robustness; "limb"; "key_configuration"). Empty when solved.
  std::map<std::string, std::string> diagnostics;
};

}  // namespace acyclic
