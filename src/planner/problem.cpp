#include "acyclic/planner/problem.hpp"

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
  sp.limbs = limbs;
  sp.heuristics = heuristics;
  sp.contacts = contactParameters();
  return sp;
}

}  // namespace acyclic
