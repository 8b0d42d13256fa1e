#include "acyclic/planner/problem.hpp"

#include <algorithm>
#include <cmath>

#include "acyclic/guide/terrain_orientation.hpp"
#include "acyclic/robot/kinematics.hpp"

namespace acyclic {

ReachabilityRequest Problem::reachabilityRequest() const {
  ReachabilityRequest r;
  r.scale = parameters.scale;
  for (const auto& name : requiredLimbs) r.requiredLimbs.push_back(robot->limbIndex(name));
  r.filters.assign(robot->limbs.size(), SurfaceFilter{});
  for (const auto& [name, filter] : surfaceFilters)
    r.filters[static_cast<std::size_t>(robot->limbIndex(name))] = filter;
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
