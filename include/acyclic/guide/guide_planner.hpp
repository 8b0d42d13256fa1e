#pragma once
/// @file
/// P1, the guide planner (paper Section IV): a Bi-RRT (OMPL's RRTConnect) over the root
/// configurations (SE(3) placement + extra root joints) whose state validity is the
/// reachability condition of eq. 5 instead of collision freedom; its path is then cut into
/// key root configurations every `step` of the weighted distance (root_path.hpp).
///
/// Determinism and threads: OMPL's global seed (ompl::RNG::setSeed) can be set only once per
/// process, so it is not used. Every random draw of the planner comes from acyclic's Rng
/// seeded with GuideParameters::seed: the state sampler is ours, RRTConnect's and the path
/// simplifier's own RNGs get local seeds, and the nearest-neighbour structure (GNAT) answers
/// exact queries whatever its internal random pivots. The same problem and seed therefore give
/// the same path in any process, and several GuidePlanner objects may plan concurrently on
/// different threads (each owns its OMPL objects; a single GuidePlanner is not thread-safe).
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "acyclic/core/error.hpp"
#include "acyclic/core/termination.hpp"
#include "acyclic/core/types.hpp"
#include "acyclic/guide/root_path.hpp"
#include "acyclic/reachability/reachability_checker.hpp"
#include "acyclic/reachability/root_configuration.hpp"
#include "acyclic/robot/robot_description.hpp"

namespace acyclic {

constexpr double kPi = 3.14159265358979323846;

struct GuideParameters {
  /// Bounds of the root position (world, m). Must be non-empty with finite corners.
  Eigen::AlignedBox3d positionBounds{Vec3(-5, -5, 0), Vec3(5, 5, 2)};
  /// Bounds of the root orientation as URDF roll, pitch, yaw (rad; R = Rz(yaw) Ry(pitch) Rx(roll)).
  /// The defaults leave the orientation free. A humanoid kept upright: roll, pitch in
  /// [-0.1, 0.1]. Sampled uniformly in these angles (uniform quaternions when unrestricted)
  /// and enforced by the validity check.
  Vec3 rpyLower{-kPi, -kPi / 2, -kPi};
  Vec3 rpyUpper{kPi, kPi / 2, kPi};
  /// Bounds of the extra root joints (size = number of extra root joints).
  VecX extraLower, extraUpper;
  double timeLimit = 10.0;  ///< s, for the RRTConnect search (simplification has its own)
  /// Also ends the search when it fires (OMPL's PlannerTerminationCondition, or-ed with the
  /// time limit); the result is then GuideStatus::TimeLimit. Planner::solve passes
  /// PlannerOptions::stop.
  TerminationCondition stop;
  std::uint64_t seed = 0;
  /// RRTConnect's range (longest tree edge, weighted distance); 0: OMPL's default, 0.2 times
  /// the space's extent.
  double range = 0.0;
  /// Motion validation: a segment is valid when the states every `validationResolution` of
  /// weighted distance along it (and its end) are. The default 0.03 is 4.3 cm of pure
  /// translation or 5.7 degrees of pure rotation with the default weights (about OMPL's own
  /// default, 1% of the space's extent, on a 3 m scene), well below the size of the volumes
  /// checked (trunk boxes >= 0.2 m, limb volumes ~1 m), so no obstacle fits between two checked
  /// states; each key configuration is checked again after discretisation.
  double validationResolution = 0.03;
  RootDistanceWeights weights;
  /// Key configurations every `step` of weighted distance (0.7 * 0.15 m: the paper's torso
  /// moving about 15 cm between postures).
  double step = 0.7 * 0.15;
  /// OMPL's path simplifier (vertex reduction + shortcuts, all motions re-validated); off by
  /// default, as in the paper.
  /// Applied to every sampled root state before its validity check (e.g. the orientation
  /// projected onto the terrain, terrain_orientation.hpp); empty: samples as drawn.
  std::function<void(RootConfiguration&)> project;
  bool simplify = false;
  int simplifyPasses = 5;
  double simplifyTimeLimit = 1.0;  ///< s
};

enum class GuideStatus {
  Solved,
  InvalidStart,  ///< the start violates the condition (or the bounds)
  InvalidGoal,   ///< the goal violates the condition (or the bounds)
  TimeLimit,     ///< no path found within timeLimit
  /// a discretised key configuration fails the condition even at the validated points next to
  /// it (only with a validation resolution coarser than the obstacles)
  InvalidKeyConfiguration,
};
/// "solved", "invalid_start", "invalid_goal", "time_limit", "invalid_key_configuration" (the
/// planner's PlanStatus names where they mean the same).
const char* toString(GuideStatus status);

struct GuideResult {
  GuideStatus status = GuideStatus::TimeLimit;
  std::string message;                               ///< one line for the user when not solved
  RootPath path;                                     ///< start ... goal (empty unless solved)
  std::vector<RootConfiguration> keyConfigurations;  ///< path.discretize(step), each valid
  int keyConfigurationsSnapped = 0;                  ///< keys moved to a validated point of their segment
  double planningSeconds = 0;
  double simplifySeconds = 0;
  long validityChecks = 0;  ///< calls of the validity function
  int treeStates = 0;       ///< states in both RRTConnect trees
  bool solved() const { return status == GuideStatus::Solved; }
};

/// The root-state validity function: the reachability condition (eq. 5) in the planner,
/// anything in tests. Called from the planning thread only.
using RootValidityFn = std::function<bool(const RootConfiguration&)>;

/// The reachability condition (eq. 5) as the planner's validity function. `checker` must
/// outlive the function; the function owns the request and one reused result, so a check
/// allocates nothing. Not for concurrent use (one checker per planner).
RootValidityFn reachabilityValidity(ReachabilityChecker& checker, ReachabilityRequest request);

/// Sets parameters.extraLower / extraUpper from the URDF limits of the description's extra
/// root joints (continuous joints: [-pi, pi]).
void setExtraJointBounds(GuideParameters& parameters, const RobotDescription& description);

class GuidePlanner {
 public:
  /// @throws InputError naming the parameter when the bounds, time limit, resolution, step or
  /// extra-joint bounds are invalid.
  GuidePlanner(RootValidityFn validity, const GuideParameters& parameters, int extraJoints = 0);
  ~GuidePlanner();
  GuidePlanner(const GuidePlanner&) = delete;
  GuidePlanner& operator=(const GuidePlanner&) = delete;

  /// Plans from start to goal. Never throws for planning failures: an invalid start or goal,
  /// or no path in the time limit, is a status with a message.
  /// @throws InputError when start/goal have the wrong number of extra joints.
  GuideResult plan(const RootConfiguration& start, const RootConfiguration& goal);

  /// The validity function plus the bounds (as the planner sees a state).
  bool isValid(const RootConfiguration& q) const;
  bool withinBounds(const RootConfiguration& q) const;
  const GuideParameters& parameters() const { return parameters_; }

 private:
  struct Impl;
  GuideParameters parameters_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace acyclic
