#pragma once
/// @file
/// A contact planning problem (paper Section II): a robot, a scene, start and goal root
/// configurations, the limbs used and every parameter of P1 and P2. Loaded from a problem
/// file by io/problem_io.hpp (format: docs/problem-format.md) or built in code.
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "acyclic/core/error.hpp"
#include "acyclic/core/types.hpp"
#include "acyclic/reachability/root_configuration.hpp"
#include "acyclic/scene/scene_edit.hpp"
#include "acyclic/scene/surface_filter.hpp"

namespace acyclic {

// A Problem names these by pointer or as results; their headers are included by whoever reads
// them (robot/robot_description.hpp, scene/scene.hpp, ...), so planner.hpp stays light.
struct RobotDescription;
class Scene;
struct ReachabilityRequest;
struct GuideParameters;
struct ContactGeneratorParameters;
struct SequencePlannerParameters;

/// Parameters of the planner, with the defaults documented in docs/problem-format.md.
struct ProblemParameters {
  double scale = 1.2;  ///< s of eq. 5: W0 scaled about each box centre (paper: 1.2, HRP-2)
  /// Guide discretisation step, as metres of pure root translation: key configurations are
  /// `0.7 * step` apart in the paper's weighted distance (paper: torso moves ~15 cm, 3 cm in the car).
  double step = 0.15;
  double friction = 0.5;    ///< default friction coefficient mu (obstacles may override)
  double robustness = 0.0;  ///< threshold on r = k b0 [N], the peer-compatible robustness (paper: 2, 10, 20)
  /// >= 0: the file gave `robustness: {fraction_of_weight: f}`; robustness = f m g (g = 9.81).
  double robustnessFractionOfWeight = -1;
  int samples = 10000;             ///< limb samples per limb database (paper: N = 10^4)
  double octreeResolution = 0.03;  ///< sample database octree leaf size [m]
  double epsilon = 0.03;           ///< candidate effector within epsilon of a surface [m]
  int maxTries = 5;                ///< MAX_TRIES of Algorithm 1
  double timeLimit = 60.0;         ///< whole planning time limit [s]
  double guideTimeLimit = 10.0;    ///< time limit of one guide search (P1) [s]
  int maxReplans = 10;             ///< guides discarded and replanned when P2 fails
  std::uint64_t seed = 0;          ///< seeds every random choice
  int threads = 1;                 ///< independent seeded attempts run in parallel; first success kept
  bool simplifyGuide = false;      ///< OMPL path shortening that keeps every state valid
  /// Guide motion validation: states every this much weighted distance along each edge.
  double validationResolution = 0.03;  ///< GuideParameters::validationResolution (the same default)
  /// `step: auto` (the default): the step derived from the planned limbs' reach (autoStep()),
  /// `step` is then set from it at load time. False: `step` as given.
  bool autoStep = true;
  /// Guide root orientation projected onto the supports under the legs (terrain_orientation.hpp).
  bool terrainOrientation = false;
  /// W0 also holds the first `trunkLimbLinks` bodies of every planned limb at the reference
  /// posture (0: the robot description's W0 only), so the guide keeps the upper limbs clear.
  int trunkLimbLinks = 0;
  /// P2 key repair (docs/key-repair.md): at most this many repaired key configurations per
  /// guide (KeyRepairParameters::maxRepairs); 0 turns the repair off (the paper's Algorithm 1).
  int keyRepairs = 6;
  /// P3 (docs/motion.md): every transition gets a whole-body motion, and a candidate state
  /// whose transition has none is refused; the plan carries the motion (Plan::motion).
  bool motion = false;
};

/// One scene edit event of the problem file (`edits`, docs/problem-format.md): when the plan
/// being executed reaches state `atState` (or the first state whose root x is >= `atX`), the
/// operations are applied to the scene and a new plan is computed from that state
/// (planner/replanning.hpp).
struct ProblemEdit {
  std::string name;                   ///< label (default "edit<i>", 1-based)
  int atState = -1;                   ///< state index of the current plan, or -1 ...
  double atX = 0;                     ///< ... the first state whose root x >= atX (when atState < 0)
  std::vector<SceneEdit> operations;  ///< removals, then moves, then additions
};

/// A start given as a full configuration (instead of a root placement only).
struct StartConfiguration {
  VecX q;  ///< size nq of the robot model
};

struct Problem {
  std::string name;  ///< from the file (default: the file name without extension)
  std::string file;  ///< the problem file, empty when built in code
  std::shared_ptr<const RobotDescription> robot;
  std::shared_ptr<const Scene> scene;
  std::string sceneFile;                ///< the scene file when the scene was given by file
  std::vector<int> limbs;               ///< limbs used (indices into robot->limbs), default all
  std::vector<std::string> heuristics;  ///< per robot limb (size robot->limbs): heuristic name in use

  RootConfiguration start, goal;
  std::optional<StartConfiguration> startConfiguration;  ///< when the file gives a full start configuration

  /// Root position bounds of P1 (empty until set: validate() rejects an empty box).
  Eigen::AlignedBox3d positionBounds;
  /// Root roll/pitch/yaw bounds of P1 [rad]; the problem file's default, every orientation.
  Vec3 rpyLower = Vec3(-M_PI, -M_PI / 2, -M_PI), rpyUpper = Vec3(M_PI, M_PI / 2, M_PI);

  std::vector<std::string> requiredLimbs;               ///< limbs whose volume must all touch (eq. 5 option)
  std::map<std::string, SurfaceFilter> surfaceFilters;  ///< per limb name: usable surfaces

  ProblemParameters parameters;
  /// Scene edits during execution, in order (empty: plan once). `scene` is the scene before any.
  std::vector<ProblemEdit> edits;

  /// The reachability request of this problem (scale, required limbs, per-limb filters),
  /// indexed like the robot's limbs.
  ReachabilityRequest reachabilityRequest() const;
  /// The guide parameters of this problem (bounds, time limit, seed, step, ...).
  GuideParameters guideParameters() const;
  /// Sets guide.project to a new TerrainOrientation over this problem's scene when
  /// parameters.terrainOrientation (one per planning thread: it holds scratch).
  void setTerrainProjection(GuideParameters& guide) const;
  /// The contact generator's parameters of this problem (epsilon, friction, robustness
  /// threshold, per-limb surface filters): one definition for the planner, the replanner and
  /// the calibration.
  ContactGeneratorParameters contactParameters() const;
  /// P2's parameters of this problem (MAX_TRIES, limbs, heuristics, contactParameters()).
  SequencePlannerParameters sequenceParameters() const;
};

/// Checks a problem before planning (loadProblem and Planner::solve call it; a problem built in
/// code gets the same checks as a file): robot and scene set, limbs listed (indices of the
/// robot's limbs, no repeat; the file loader's default is every limb), one heuristic per robot
/// limb or none, finite non-empty bounds, start and goal finite and inside them, parameters in
/// range. @throws InputError naming the field (problem.file as the file).
void validate(const Problem& problem);

/// `step: auto`: a quarter of the mean reach of the planned legs (the limbs with a surface
/// filter narrower than pi; every planned limb when none is), the reach of a limb being the
/// distance from its root joint to its effector point in the reference posture; rounded to the
/// centimetre, within [0.03, 0.3] m. HRP-2's legs and HyQ's give 0.15 m, the paper's step.
/// `filters` is indexed like the robot's limbs.
double autoStep(const RobotDescription& robot, const std::vector<int>& limbs,
                const std::vector<SurfaceFilter>& filters);

/// Adds to robot.trunkVolume (W0) one box per body of the first `links` joints of each planned
/// limb: the bounding box, in the root frame at the reference posture, of the body's collision
/// geometry (the rule of the description's `trunk_volume.links`). Bodies without geometry and
/// bodies already in W0 (same link) are skipped. `trunk_limb_links` of the problem file.
void addLimbLinksToTrunk(RobotDescription& robot, const std::vector<int>& limbs, int links);

}  // namespace acyclic
