#pragma once
/// @file
/// What Planner::prepare (planner.hpp) builds once per robot and limbs: the limb volumes W^k and
/// the limb sample databases. planner.hpp only names it, so a planner user compiles the
/// databases' and volumes' headers only when it reads a set-up.
#include <memory>
#include <vector>

#include "acyclic/contact/limb_sample_database.hpp"
#include "acyclic/core/error.hpp"
#include "acyclic/planner/problem.hpp"
#include "acyclic/reachability/reachability_volumes.hpp"
#include "acyclic/robot/robot_description.hpp"

namespace acyclic {

class SamplingHullCache;  // acyclic/reachability/limb_self_collision.hpp

/// What a solve needs besides the scene and that depends on the robot only: the limb volumes W^k
/// and the sample databases of the problem's limbs (Planner::prepare). Immutable once built, so
/// one set-up serves every solve of the same robot, limbs and sample parameters, on any thread
/// (acyclic bench: N runs, one set-up).
/// What Planner::prepare builds once per (robot, limbs, sample parameters). Owns everything it
/// points to (the description is shared; `databases` points into `storage`): it moves but
/// does not copy, so no pointer into it dangles.
struct PlannerSetup {
  PlannerSetup() = default;
  PlannerSetup(const PlannerSetup&) = delete;
  PlannerSetup& operator=(const PlannerSetup&) = delete;
  PlannerSetup(PlannerSetup&&) = default;
  PlannerSetup& operator=(PlannerSetup&&) = default;
  ~PlannerSetup() = default;

  ReachabilityVolumes volumes;
  std::vector<LimbSampleDatabase> storage;           ///< indexed like the robot's limbs (unused limbs empty)
  std::vector<const LimbSampleDatabase*> databases;  ///< into storage; null for limbs not planned
  std::shared_ptr<const RobotDescription> robot;     ///< the description it was built for
  std::vector<int> limbs;                            ///< the limbs with a database
  int samples = 0;
  double octreeResolution = 0;
  double seconds = 0;  ///< time spent loading or building
  /// The robot geometries' convex hulls (computed once on first use), shared by the builds and
  /// the contact-acceptance test.
  std::shared_ptr<const SamplingHullCache> hulls;
  /// True when `problem` can use this set-up: same robot description object, its limbs among
  /// those prepared, same sample count and octree resolution.
  bool fits(const Problem& problem) const;
};

}  // namespace acyclic
