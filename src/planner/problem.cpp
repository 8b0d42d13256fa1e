#include "acyclic/planner/problem.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>

#include "acyclic/core/error.hpp"

#include "acyclic/contact/contact_generator.hpp"
#include "acyclic/contact/contact_sequence_planner.hpp"
#include "acyclic/contact/heuristic.hpp"
#include "acyclic/guide/guide_planner.hpp"
#include "acyclic/guide/terrain_orientation.hpp"
#include "acyclic/reachability/reachability_checker.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "acyclic/robot/robot_description.hpp"
#include "acyclic/scene/scene.hpp"

namespace acyclic {

namespace {
std::string vec(const Vec3& v) {
  char b[96];
  std::snprintf(b, sizeof b, "(%g, %g, %g)", v.x(), v.y(), v.z());
  return b;
}
}  // namespace

void validate(const Problem& p) {
  auto fail = [&](const std::string& field, const std::string& message) { throw InputError(p.file, field, message); };
  if (!p.robot) fail("robot", "the problem has no robot");
  if (!p.scene) fail("scene", "the problem has no scene");
  const RobotDescription& robot = *p.robot;
  const int L = static_cast<int>(robot.limbs.size());
  if (p.limbs.empty())
    fail("limbs", "the problem plans no limb (list indices of the robot's " + std::to_string(L) +
                      " limbs; a problem file's default is all of them)");
  for (std::size_t i = 0; i < p.limbs.size(); ++i) {
    const int k = p.limbs[i];
    if (k < 0 || k >= L) fail("limbs", "no limb " + std::to_string(k) + " (the robot has " + std::to_string(L) + ")");
    if (std::find(p.limbs.begin(), p.limbs.begin() + static_cast<std::ptrdiff_t>(i), k) !=
        p.limbs.begin() + static_cast<std::ptrdiff_t>(i))
      fail("limbs", "limb '" + robot.limbs[static_cast<std::size_t>(k)].name + "' listed twice");
  }
  if (!p.heuristics.empty() && p.heuristics.size() != robot.limbs.size())
    fail("heuristics",
         "expected one entry per robot limb (" + std::to_string(L) + "), got " + std::to_string(p.heuristics.size()));
  for (const int k : p.limbs) {  // the heuristic each planned limb uses (empty: the description's)
    const std::size_t l = static_cast<std::size_t>(k);
    if (l < p.heuristics.size() && !p.heuristics[l].empty())
      checkHeuristicName(p.heuristics[l], p.file, "heuristics");
    else
      checkHeuristicName(robot.limbs[l].heuristic, robot.file, "limbs[" + std::to_string(k) + "].heuristic");
  }
  const Eigen::AlignedBox3d& b = p.positionBounds;
  if (b.isEmpty() || !b.min().allFinite() || !b.max().allFinite())
    fail("bounds.position", "expected finite bounds with min <= max, got " + vec(b.min()) + " .. " + vec(b.max()));
  if (!p.rpyLower.allFinite() || !p.rpyUpper.allFinite() || (p.rpyLower.array() > p.rpyUpper.array()).any())
    fail("bounds.rpy", "expected finite bounds with min <= max, got " + vec(p.rpyLower) + " .. " + vec(p.rpyUpper));
  for (const auto& [field, r] :
       {std::pair<const char*, const RootConfiguration*>{"start", &p.start}, {"goal", &p.goal}}) {
    if (!r->position.allFinite() || !r->orientation.coeffs().allFinite() || !r->extraJoints.allFinite())
      fail(field, "the root configuration is not finite");
    if (std::abs(r->orientation.norm() - 1) > 1e-6) fail(field, "the root orientation is not a unit quaternion");
    if (!b.contains(r->position))
      fail(field,
           "root position " + vec(r->position) + " is outside the bounds " + vec(b.min()) + " .. " + vec(b.max()));
  }
  const ProblemParameters& q = p.parameters;
  constexpr double kInf = std::numeric_limits<double>::max();
  auto range = [&](const char* name, double v, double lo, double hi) {
    if (!(v >= lo && v <= hi))
      fail(std::string("parameters.") + name,
           (hi < kInf ? "expected a number in [" + formatNumber(lo) + ", " + formatNumber(hi) + "]"
                      : "expected a number >= " + formatNumber(lo)) +
               ", got " + formatNumber(v));
  };
  range("scale", q.scale, 1.0, 10.0);
  range("step", q.step, 1e-6, kInf);
  range("friction", q.friction, 0.0, kInf);
  range("robustness", q.robustness, 0.0, kInf);
  range("samples", q.samples, 1, kInf);
  range("octree_resolution", q.octreeResolution, 1e-6, kInf);
  range("epsilon", q.epsilon, 0.0, kInf);
  range("max_tries", q.maxTries, 0, kInf);  // 0: no candidate is tried (tests)
  range("time_limit", q.timeLimit, 0.0, kInf);
  range("guide_time_limit", q.guideTimeLimit, 0.0, kInf);
  range("max_replans", q.maxReplans, 0, kInf);
  range("threads", q.threads, 1, kInf);
  range("validation_resolution", q.validationResolution, 1e-9, kInf);
  range("trunk_limb_links", q.trunkLimbLinks, 0, kInf);
  range("key_repairs", q.keyRepairs, 0, kInf);
}

ReachabilityRequest Problem::reachabilityRequest() const {
  ReachabilityRequest r;
  r.scale = parameters.scale;
  for (const auto& limb : requiredLimbs) r.requiredLimbs.push_back(robot->limbIndex(limb));
  r.filters.assign(robot->limbs.size(), SurfaceFilter{});
  for (const auto& [limb, filter] : surfaceFilters)
    r.filters[static_cast<std::size_t>(robot->limbIndex(limb))] = filter;
  return r;
}

GuideParameters Problem::guideParameters() const {
  GuideParameters g;
  g.positionBounds = positionBounds;
  g.rpyLower = rpyLower;
  g.rpyUpper = rpyUpper;
  setExtraJointBounds(g, *robot);
  g.timeLimit = parameters.guideTimeLimit;
  g.seed = parameters.seed;
  g.step = g.weights.translation * parameters.step;
  g.simplify = parameters.simplifyGuide;
  g.validationResolution = parameters.validationResolution;
  return g;
}

void Problem::setTerrainProjection(GuideParameters& guide) const {
  if (!parameters.terrainOrientation) return;
  auto t =
      std::make_shared<TerrainOrientation>(*robot, *scene, limbs, reachabilityRequest().filters, rpyLower, rpyUpper);
  guide.project = [t](RootConfiguration& r) { t->project(r); };
}

ContactGeneratorParameters Problem::contactParameters() const {
  ContactGeneratorParameters c;
  c.epsilon = parameters.epsilon;
  c.defaultFriction = parameters.friction;
  c.robustnessThreshold = parameters.robustness;
  c.surfaceFilters = reachabilityRequest().filters;
  return c;
}

SequencePlannerParameters Problem::sequenceParameters() const {
  SequencePlannerParameters sp;
  sp.maxTries = parameters.maxTries;
  sp.repair.maxRepairs = parameters.keyRepairs;
  sp.repair.enabled = parameters.keyRepairs > 0;
  sp.limbs = limbs;
  sp.heuristics = heuristics;
  sp.contacts = contactParameters();
  return sp;
}

double autoStep(const RobotDescription& robot, const std::vector<int>& limbs,
                const std::vector<SurfaceFilter>& filters) {
  VecX q = robot.defaultConfiguration();
  setRootPlacement(robot.model, q, Iso3::Identity());
  RobotData data(robot.model);
  forwardKinematics(robot.model, data, q);
  auto reach = [&](bool legsOnly, int& n) {
    double sum = 0;
    n = 0;
    for (int k : limbs) {
      const auto K = static_cast<std::size_t>(k);
      if (legsOnly && !(K < filters.size() && filters[K].maxAngle < 3.14159)) continue;
      const Limb& limb = robot.limbs[K];
      const Vec3 root = data.X_WJ[static_cast<std::size_t>(limb.joints.front())].translation();
      sum += (framePoint(data, limb.effectorFrame, limb.effectorOffset) - root).norm();
      ++n;
    }
    return sum;
  };
  int n = 0;
  double sum = reach(true, n);
  if (n == 0) sum = reach(false, n);
  if (n == 0) return ProblemParameters{}.step;
  return std::clamp(std::round(25.0 * sum / n) / 100.0, 0.03, 0.3);
}

void addLimbLinksToTrunk(RobotDescription& robot, const std::vector<int>& limbs, int links) {
  VecX q = robot.defaultConfiguration();
  setRootPlacement(robot.model, q, Iso3::Identity());
  RobotData data(robot.model);
  forwardKinematics(robot.model, data, q);
  for (int k : limbs) {
    const Limb& limb = robot.limbs[static_cast<std::size_t>(k)];
    const int n = std::min<int>(links, static_cast<int>(limb.joints.size()));
    for (int i = 0; i < n; ++i) {
      const int joint = limb.joints[static_cast<std::size_t>(i)];
      const std::vector<int> ids = robot.collision.geometriesOfJoints({joint});
      if (ids.empty()) continue;
      Eigen::AlignedBox3d box;
      for (int g : ids) {
        const auto& geom = robot.collision.geometry(g);
        const Iso3 X = data.X_WJ[static_cast<std::size_t>(geom.joint)] * geom.X_JG;
        for (const auto& v : geom.mesh.vertices) box.extend(X * v);
      }
      const std::string source = "limb " + limb.name + " joint " + robot.model.joint(joint).name;
      bool known = false;
      for (const TrunkBox& b : robot.trunkVolume)
        known |= b.source == source || (b.X_RB.translation() - box.center()).norm() < 1e-9;
      if (known) continue;
      TrunkBox tb;
      tb.X_RB = Iso3::Identity();
      tb.X_RB.translation() = box.center();
      tb.size = box.sizes();
      tb.joint = joint;
      tb.source = source;
      robot.trunkVolume.push_back(tb);
    }
  }
}

}  // namespace acyclic
