#include "acyclic/guide/guide_planner.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>

#include "acyclic/core/error.hpp"
#include "acyclic/core/rng.hpp"
#include "acyclic/core/se3.hpp"
#include "acyclic/core/stopwatch.hpp"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace acyclic {

const char* toString(GuideStatus status) {
  switch (status) {
    case GuideStatus::Solved:
      return "solved";
    case GuideStatus::InvalidStart:
      return "invalid_start";
    case GuideStatus::InvalidGoal:
      return "invalid_goal";
    case GuideStatus::TimeLimit:
      return "time_limit";
    case GuideStatus::InvalidKeyConfiguration:
      return "invalid_key_configuration";
  }
  return "?";
}

namespace {

// OMPL prints warnings (e.g. "no solution found") to stdout; acyclic reports statuses instead.
void silenceOmpl() {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); });
}

// State layout: component 0 = R^3 position, 1 = SO(3), 2 = R^n extra joints (when n > 0).
void toRoot(const ob::State* s, RootConfiguration& q) {
  const auto* c = s->as<ob::CompoundState>();
  const auto* p = c->as<ob::RealVectorStateSpace::StateType>(0);
  const auto* r = c->as<ob::SO3StateSpace::StateType>(1);
  q.position = Vec3(p->values[0], p->values[1], p->values[2]);
  q.orientation = Quat(r->w, r->x, r->y, r->z);
  const int n = static_cast<int>(q.extraJoints.size());
  if (n > 0) {
    const auto* e = c->as<ob::RealVectorStateSpace::StateType>(2);
    for (int i = 0; i < n; ++i) q.extraJoints[i] = e->values[i];
  }
}

void fromRoot(const RootConfiguration& q, ob::State* s) {
  auto* c = s->as<ob::CompoundState>();
  auto* p = c->as<ob::RealVectorStateSpace::StateType>(0);
  auto* r = c->as<ob::SO3StateSpace::StateType>(1);
  for (int i = 0; i < 3; ++i) p->values[i] = q.position[i];
  const Quat o = q.orientation.normalized();
  r->x = o.x(), r->y = o.y(), r->z = o.z(), r->w = o.w();
  for (int i = 0; i < static_cast<int>(q.extraJoints.size()); ++i) {
    c->as<ob::RealVectorStateSpace::StateType>(2)->values[i] = q.extraJoints[i];
  }
}

bool rpyUnrestricted(const GuideParameters& p) {
  return p.rpyLower[0] <= -kPi && p.rpyUpper[0] >= kPi && p.rpyLower[1] <= -kPi / 2 && p.rpyUpper[1] >= kPi / 2 &&
         p.rpyLower[2] <= -kPi && p.rpyUpper[2] >= kPi;
}

// Samples from acyclic's Rng (OMPL's own RNG cannot be seeded per planner in a way that is
// reproducible across runs of the same process).
class RootSampler : public ob::StateSampler {
 public:
  RootSampler(const ob::StateSpace* space, const GuideParameters& p, int extra)
      : ob::StateSampler(space), p_(p), extra_(extra), rng_(p.seed), free_(rpyUnrestricted(p)) {}

  void sampleUniform(ob::State* s) override {
    q_.extraJoints.resize(extra_);
    for (int i = 0; i < 3; ++i) {
      q_.position[i] = rng_.uniform(p_.positionBounds.min()[i], p_.positionBounds.max()[i]);
    }
    if (free_) {
      q_.orientation = rng_.quaternion();
    } else {
      Vec3 rpy;
      for (int i = 0; i < 3; ++i) rpy[i] = rng_.uniform(p_.rpyLower[i], p_.rpyUpper[i]);
      q_.orientation = Quat(rotationFromRpy(rpy));
    }
    for (int i = 0; i < extra_; ++i) q_.extraJoints[i] = rng_.uniform(p_.extraLower[i], p_.extraUpper[i]);
    if (p_.project) p_.project(q_);
    fromRoot(q_, s);
  }
  void sampleUniformNear(ob::State* s, const ob::State* near, double distance) override {
    toRootSized(near);
    for (int i = 0; i < 3; ++i) {
      q_.position[i] = std::clamp(q_.position[i] + rng_.uniform(-distance, distance), p_.positionBounds.min()[i],
                                  p_.positionBounds.max()[i]);
    }
    perturbRotation(rng_.uniform(0, distance));
    for (int i = 0; i < extra_; ++i) {
      q_.extraJoints[i] =
          std::clamp(q_.extraJoints[i] + rng_.uniform(-distance, distance), p_.extraLower[i], p_.extraUpper[i]);
    }
    if (p_.project) p_.project(q_);
    fromRoot(q_, s);
  }
  void sampleGaussian(ob::State* s, const ob::State* mean, double stdDev) override {
    toRootSized(mean);
    for (int i = 0; i < 3; ++i) {
      q_.position[i] =
          std::clamp(q_.position[i] + stdDev * rng_.normal(), p_.positionBounds.min()[i], p_.positionBounds.max()[i]);
    }
    perturbRotation(std::abs(stdDev * rng_.normal()));
    for (int i = 0; i < extra_; ++i) {
      q_.extraJoints[i] = std::clamp(q_.extraJoints[i] + stdDev * rng_.normal(), p_.extraLower[i], p_.extraUpper[i]);
    }
    if (p_.project) p_.project(q_);
    fromRoot(q_, s);
  }

 private:
  void toRootSized(const ob::State* s) {
    q_.extraJoints.resize(extra_);
    toRoot(s, q_);
  }
  void perturbRotation(double angle) {
    Vec3 axis(rng_.normal(), rng_.normal(), rng_.normal());
    if (axis.norm() < 1e-12) axis = Vec3::UnitZ();
    q_.orientation = (Quat(Eigen::AngleAxisd(angle, axis.normalized())) * q_.orientation).normalized();
  }
  const GuideParameters& p_;
  int extra_;
  Rng rng_;
  bool free_;
  RootConfiguration q_;
};

}  // namespace

// Named, not anonymous: GuidePlanner::Impl (external linkage) holds them.
namespace detail {

// Motion validation by discretisation: the states every `resolution` of weighted distance
// along the interpolated segment, and its end, must be valid (the start is known valid).
class ResolutionMotionValidator : public ob::MotionValidator {
 public:
  ResolutionMotionValidator(ob::SpaceInformation* si, double resolution)
      : ob::MotionValidator(si), resolution_(resolution), tmp_(si->allocState()) {}
  ~ResolutionMotionValidator() override { si_->freeState(tmp_); }

  // A motion not fully checked by the deadline is refused (never accepted unchecked): the
  // number of checks of one segment grows with its length / resolution, an input.
  void setDeadline(std::chrono::steady_clock::time_point t) { deadline_ = t; }

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    if (!si_->isValid(s2)) return invalid();
    const int n = segments(s1, s2);
    if (n < 0) return invalid();
    for (int i = 1; i < n; ++i) {
      if (expired(i)) return invalid();
      si_->getStateSpace()->interpolate(s1, s2, static_cast<double>(i) / n, tmp_);
      if (!si_->isValid(tmp_)) return invalid();
    }
    ++valid_;
    return true;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& lastValid) const override {
    const int n = segments(s1, s2);
    if (n < 0) {
      lastValid.second = 0;
      if (lastValid.first) si_->copyState(lastValid.first, s1);
      return invalid();
    }
    for (int i = 1; i <= n; ++i) {
      if (expired(i)) {
        lastValid.second = static_cast<double>(i - 1) / n;
        if (lastValid.first) si_->getStateSpace()->interpolate(s1, s2, lastValid.second, lastValid.first);
        return invalid();
      }
      const double t = static_cast<double>(i) / n;
      si_->getStateSpace()->interpolate(s1, s2, t, tmp_);
      if (!si_->isValid(tmp_)) {
        lastValid.second = static_cast<double>(i - 1) / n;
        if (lastValid.first) si_->getStateSpace()->interpolate(s1, s2, lastValid.second, lastValid.first);
        return invalid();
      }
    }
    ++valid_;
    return true;
  }
  // Segments of the motion, -1 when their count is not finite or beyond kMaxSegments (the
  // double -> int conversion of a huge count would be undefined: a check that skips the
  // segment's interior, as validation_resolution 1e-300 once did).
  int segments(const ob::State* s1, const ob::State* s2) const {
    const double n = std::ceil(si_->distance(s1, s2) / resolution_);
    if (!(n <= kMaxSegments)) return -1;
    return std::max(1, static_cast<int>(n));
  }

 private:
  static constexpr double kMaxSegments = 1e9;
  bool expired(int i) const { return (i & 63) == 0 && std::chrono::steady_clock::now() > deadline_; }
  std::chrono::steady_clock::time_point deadline_ = std::chrono::steady_clock::time_point::max();
  bool invalid() const {
    ++invalid_;
    return false;
  }
  double resolution_;
  ob::State* tmp_;
};

class SeededRRTConnect : public og::RRTConnect {
 public:
  SeededRRTConnect(const ob::SpaceInformationPtr& si, std::uint32_t seed) : og::RRTConnect(si) {
    rng_.setLocalSeed(seed);
  }
};

}  // namespace detail

namespace {

class SeededSimplifier : public og::PathSimplifier {
 public:
  SeededSimplifier(const ob::SpaceInformationPtr& si, std::uint32_t seed) : og::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

std::uint32_t ompl32(std::uint64_t seed, std::uint64_t k) {
  const std::uint32_t s = static_cast<std::uint32_t>(Rng(seed).split(k).next() >> 32);
  return s == 0 ? 1u : s;  // OMPL refuses the seed 0
}

}  // namespace

struct GuidePlanner::Impl {
  RootValidityFn validity;
  int extra = 0;
  std::shared_ptr<ob::CompoundStateSpace> space;
  ob::SpaceInformationPtr si;
  std::shared_ptr<detail::SeededRRTConnect> planner;
  std::shared_ptr<detail::ResolutionMotionValidator> validator;
  mutable RootConfiguration scratch;
  mutable long checks = 0;

  // The steps of plan.
  ob::PlannerStatus search(const GuideParameters& parameters, const RootConfiguration& start,
                           const RootConfiguration& goal, std::shared_ptr<ob::ProblemDefinition>& pdef);
  std::string closestToGoal(ob::PlannerStatus st, const RootConfiguration& start, const RootConfiguration& goal,
                            int& treeStates) const;
  void simplify(const GuideParameters& parameters, og::PathGeometric& geometric, GuideResult& res) const;
};

namespace {
void checkParameters(const GuideParameters& p, int extra) {
  const auto& b = p.positionBounds;
  if (b.isEmpty() || !b.min().allFinite() || !b.max().allFinite() || (b.sizes().array() <= 0).any()) {
    throw InputError("", "guide.position_bounds", "expected finite bounds with min < max on every axis");
  }
  for (int i = 0; i < 3; ++i) {
    if (!(p.rpyLower[i] <= p.rpyUpper[i]) || !std::isfinite(p.rpyLower[i]) || !std::isfinite(p.rpyUpper[i])) {
      throw InputError("", "guide.rpy_bounds", "expected finite roll/pitch/yaw bounds with lower <= upper");
    }
  }
  if (p.extraLower.size() != extra || p.extraUpper.size() != extra) {
    throw InputError("", "guide.extra_joint_bounds",
                     "expected " + std::to_string(extra) + " lower and upper bounds (one per extra root joint)");
  }
  for (int i = 0; i < extra; ++i) {
    if (!(p.extraLower[i] < p.extraUpper[i]) || !std::isfinite(p.extraLower[i]) || !std::isfinite(p.extraUpper[i])) {
      throw InputError("", "guide.extra_joint_bounds", "expected finite bounds with lower < upper");
    }
  }
  if (extra > kMaxExtraRootJoints) {
    throw InputError("", "extra_root_joints", "at most " + std::to_string(kMaxExtraRootJoints) + " are supported");
  }
  if (!(p.timeLimit > 0) || !std::isfinite(p.timeLimit)) {
    throw InputError("", "guide.time_limit", "expected a finite time limit > 0 s");
  }
  if (!(p.validationResolution > 0) || !std::isfinite(p.validationResolution)) {
    throw InputError("", "guide.validation_resolution", "expected a finite resolution > 0");
  }
  if (!(p.step > 0) || !std::isfinite(p.step)) throw InputError("", "guide.step", "expected a finite step > 0");
  if (!(p.range >= 0) || !std::isfinite(p.range)) throw InputError("", "guide.range", "expected a finite range >= 0");
  if (p.weights.translation <= 0 || p.weights.orientation < 0 || p.weights.extraJoints < 0) {
    throw InputError("", "guide.weights", "expected translation > 0, orientation >= 0, extra joints >= 0");
  }
}
}  // namespace

GuidePlanner::GuidePlanner(RootValidityFn validity, const GuideParameters& parameters, int extraJoints)
    : parameters_(parameters), impl_(std::make_unique<Impl>()) {
  checkParameters(parameters_, extraJoints);
  silenceOmpl();
  auto& m = *impl_;
  m.validity = std::move(validity);
  m.extra = extraJoints;
  m.scratch.extraJoints.resize(extraJoints);

  // Weighted distance of root_path.hpp: OMPL's SO(3) distance is the quaternion arc length,
  // half the rotation angle, hence twice the orientation weight.
  m.space = std::make_shared<ob::CompoundStateSpace>();
  auto r3 = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds b3(3);
  for (int i = 0; i < 3; ++i) {
    b3.setLow(i, parameters_.positionBounds.min()[i]);
    b3.setHigh(i, parameters_.positionBounds.max()[i]);
  }
  r3->setBounds(b3);
  m.space->addSubspace(r3, parameters_.weights.translation);
  m.space->addSubspace(std::make_shared<ob::SO3StateSpace>(), 2.0 * parameters_.weights.orientation);
  if (extraJoints > 0) {
    auto rn = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(extraJoints));
    ob::RealVectorBounds bn(static_cast<unsigned>(extraJoints));
    for (int i = 0; i < extraJoints; ++i) {
      bn.setLow(i, parameters_.extraLower[i]);
      bn.setHigh(i, parameters_.extraUpper[i]);
    }
    rn->setBounds(bn);
    m.space->addSubspace(rn, parameters_.weights.extraJoints);
  }
  m.space->lock();
  const GuideParameters* params = &parameters_;
  m.space->setStateSamplerAllocator([params, extraJoints](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<RootSampler>(s, *params, extraJoints);
  });

  m.si = std::make_shared<ob::SpaceInformation>(m.space);
  Impl* impl = impl_.get();
  GuidePlanner* self = this;
  m.si->setStateValidityChecker([impl, self](const ob::State* s) {
    toRoot(s, impl->scratch);
    return self->isValid(impl->scratch);
  });
  m.validator = std::make_shared<detail::ResolutionMotionValidator>(m.si.get(), parameters_.validationResolution);
  m.si->setMotionValidator(m.validator);
  m.si->setup();
}

GuidePlanner::~GuidePlanner() = default;

RootValidityFn reachabilityValidity(ReachabilityChecker& checker, ReachabilityRequest request) {
  auto result = std::make_shared<ReachabilityResult>();
  auto req = std::make_shared<const ReachabilityRequest>(std::move(request));
  return [&checker, req, result](const RootConfiguration& q) { return checker.check(q, *req, *result); };
}

void setExtraJointBounds(GuideParameters& p, const RobotDescription& d) {
  const int n = static_cast<int>(d.extraRootJoints.size());
  p.extraLower.resize(n);
  p.extraUpper.resize(n);
  for (int i = 0; i < n; ++i) {
    const Joint& j = d.model.joint(d.extraRootJoints[static_cast<std::size_t>(i)]);
    p.extraLower[i] = std::isfinite(j.lower) ? j.lower : -kPi;
    p.extraUpper[i] = std::isfinite(j.upper) ? j.upper : kPi;
  }
}

bool GuidePlanner::withinBounds(const RootConfiguration& q) const {
  const auto& p = parameters_;
  if (!q.position.allFinite() || !p.positionBounds.contains(q.position)) return false;
  if (q.extraJoints.size() != impl_->extra) return false;
  for (int i = 0; i < impl_->extra; ++i) {
    if (!(q.extraJoints[i] >= p.extraLower[i] && q.extraJoints[i] <= p.extraUpper[i])) return false;
  }
  if (!rpyUnrestricted(p)) {
    const Vec3 rpy = rpyFromRotation(q.orientation.normalized().toRotationMatrix());
    for (int i = 0; i < 3; ++i) {
      if (rpy[i] < p.rpyLower[i] - 1e-12 || rpy[i] > p.rpyUpper[i] + 1e-12) return false;
    }
  }
  return true;
}

bool GuidePlanner::isValid(const RootConfiguration& q) const {
  ++impl_->checks;
  return withinBounds(q) && impl_->validity(q);
}

// The search from start to goal (RRT-Connect) within the time limit, or until parameters.stop.
ob::PlannerStatus GuidePlanner::Impl::search(const GuideParameters& parameters, const RootConfiguration& start,
                                             const RootConfiguration& goal,
                                             std::shared_ptr<ob::ProblemDefinition>& pdef) {
  // A fresh problem and a cleared planner for every call: the same inputs give the same path.
  pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> s(space), g(space);
  fromRoot(start, s.get());
  fromRoot(goal, g.get());
  pdef->setStartAndGoalStates(s, g);
  // A new planner per call as well: RRTConnect's own RNG and trees start from the seed again.
  planner = std::make_shared<detail::SeededRRTConnect>(si, ompl32(parameters.seed, 1));
  if (parameters.range > 0) planner->setRange(parameters.range);
  planner->setProblemDefinition(pdef);
  planner->setup();
  const auto now = std::chrono::steady_clock::now();
  validator->setDeadline(now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                   std::chrono::duration<double>(parameters.timeLimit)));
  const ob::PlannerTerminationCondition timed = ob::timedPlannerTerminationCondition(parameters.timeLimit);
  const TerminationCondition& stop = parameters.stop;
  const ob::PlannerStatus st = stop.active()
                                   ? planner->solve(ob::plannerOrTerminationCondition(
                                         timed, ob::PlannerTerminationCondition([&stop]() { return stop(); })))
                                   : planner->solve(timed);
  validator->setDeadline(std::chrono::steady_clock::time_point::max());
  return st;
}

// The size of the search's trees (treeStates) and, when it failed, where it got stuck: the
// start tree's state nearest the goal (a message suffix).
std::string GuidePlanner::Impl::closestToGoal(ob::PlannerStatus st, const RootConfiguration& start,
                                              const RootConfiguration& goal, int& treeStates) const {
  std::string closest;
  ob::PlannerData data(si);
  planner->getPlannerData(data);
  treeStates = static_cast<int>(data.numVertices());
  if (st != ob::PlannerStatus::EXACT_SOLUTION) {
    RootConfiguration q;
    q.extraJoints.resize(extra);
    double best = std::numeric_limits<double>::infinity();
    Vec3 at = start.position;
    for (unsigned i = 0; i < data.numVertices(); ++i) {
      const ob::PlannerDataVertex& v = data.getVertex(i);
      if (v.getTag() != 1) continue;  // RRTConnect tags its start tree 1, its goal tree 2
      toRoot(v.getState(), q);
      const double d = (q.position - goal.position).norm();
      if (d < best) {
        best = d;
        at = q.position;
      }
    }
    if (std::isfinite(best)) {
      char buf[160];
      std::snprintf(buf, sizeof buf,
                    "; closest root to the goal reached from the start: (%.3f, %.3f, %.3f), %.3f m away", at.x(),
                    at.y(), at.z(), best);
      closest = buf;
    }
  }
  return closest;
}

// Path simplification (seeded), within its passes and time limit.
void GuidePlanner::Impl::simplify(const GuideParameters& parameters, og::PathGeometric& geometric,
                                  GuideResult& res) const {
  Stopwatch ssw;
  validator->setDeadline(std::chrono::steady_clock::now() +
                         std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                             std::chrono::duration<double>(parameters.simplifyTimeLimit)));
  SeededSimplifier simplifier(si, ompl32(parameters.seed, 2));
  for (int pass = 0; pass < parameters.simplifyPasses && ssw.seconds() < parameters.simplifyTimeLimit; ++pass) {
    bool changed = simplifier.reduceVertices(geometric);
    changed |= simplifier.shortcutPath(geometric);
    changed |= simplifier.collapseCloseVertices(geometric);
    if (!changed) break;
  }
  res.simplifySeconds = ssw.seconds();
  validator->setDeadline(std::chrono::steady_clock::time_point::max());
}

namespace {
// The path's waypoints, with the exact endpoints (the OMPL copies went through the quaternion
// normalisation only).
void readWaypoints(const og::PathGeometric& geometric, int extra, const RootConfiguration& start,
                   const RootConfiguration& goal, RootPath& path) {
  RootConfiguration q;
  q.extraJoints.resize(extra);
  path.waypoints.reserve(geometric.getStateCount());
  for (std::size_t i = 0; i < geometric.getStateCount(); ++i) {
    toRoot(geometric.getState(i), q);
    path.waypoints.push_back(q);
  }
  path.waypoints.front() = start;
  path.waypoints.back() = goal;
}

// A key configuration that fails, moved to the nearer validated resolution point of the path
// segment holding it (a thin obstacle between checks). false when none is valid.
bool snapKey(const GuidePlanner& planner, const RootPath& path, const GuideParameters& parameters,
             RootConfiguration& key) {
  const auto& w = parameters.weights;
  for (std::size_t i = 1; i < path.waypoints.size(); ++i) {
    const auto& a = path.waypoints[i - 1];
    const auto& b = path.waypoints[i];
    const double d = rootDistance(a, b, w);
    const double da = rootDistance(a, key, w), db = rootDistance(key, b, w);
    if (d <= 0 || std::abs(da + db - d) > 1e-9 * (1 + d)) continue;
    const int n = static_cast<int>(std::clamp(std::ceil(d / parameters.validationResolution), 1.0, 1e9));
    const double t = da / d;
    const int lo = static_cast<int>(std::floor(t * n)), hi = lo + 1;
    for (int k : {(t * n - lo < 0.5 ? lo : hi), (t * n - lo < 0.5 ? hi : lo)}) {
      const RootConfiguration c = interpolate(a, b, static_cast<double>(std::clamp(k, 0, n)) / n);
      if (planner.isValid(c)) {
        key = c;
        return true;
      }
    }
  }
  return false;
}
}  // namespace

GuideResult GuidePlanner::plan(const RootConfiguration& start, const RootConfiguration& goal) {
  auto& m = *impl_;
  GuideResult res;
  if (start.extraJoints.size() != m.extra || goal.extraJoints.size() != m.extra) {
    throw InputError("", "start/goal", "expected " + std::to_string(m.extra) + " extra root joint values");
  }
  Stopwatch sw;
  m.checks = 0;
  auto finish = [&](GuideStatus status, std::string message) {
    res.status = status;
    res.message = std::move(message);
    res.planningSeconds = sw.seconds();
    res.validityChecks = m.checks;
    return res;
  };
  if (!withinBounds(start)) return finish(GuideStatus::InvalidStart, "start root configuration outside the bounds");
  if (!isValid(start)) return finish(GuideStatus::InvalidStart, "start root configuration violates the condition");
  if (!withinBounds(goal)) return finish(GuideStatus::InvalidGoal, "goal root configuration outside the bounds");
  if (!isValid(goal)) return finish(GuideStatus::InvalidGoal, "goal root configuration violates the condition");

  std::shared_ptr<ob::ProblemDefinition> pdef;
  const ob::PlannerStatus st = m.search(parameters_, start, goal, pdef);
  const std::string closest = m.closestToGoal(st, start, goal, res.treeStates);
  if (st != ob::PlannerStatus::EXACT_SOLUTION) {
    m.planner->clear();
    return finish(GuideStatus::TimeLimit, "no guide path found within " + std::to_string(parameters_.timeLimit) +
                                              " s (" + std::to_string(res.treeStates) + " states explored" + closest +
                                              ")");
  }
  auto path = std::static_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
  og::PathGeometric geometric(*path);
  res.planningSeconds = sw.seconds();
  if (parameters_.simplify) m.simplify(parameters_, geometric, res);
  readWaypoints(geometric, m.extra, start, goal, res.path);

  // Key configurations: each must satisfy the condition. A key between two validated
  // resolution points of its segment that fails (a thin obstacle between checks) is moved to
  // the nearer validated point.
  res.keyConfigurations = res.path.discretize(parameters_.step, parameters_.weights);
  for (auto& key : res.keyConfigurations) {
    if (isValid(key)) continue;
    if (!snapKey(*this, res.path, parameters_, key)) {
      m.planner->clear();
      return finish(GuideStatus::InvalidKeyConfiguration,
                    "a key configuration of the guide path violates the condition (lower validation_resolution)");
    }
    ++res.keyConfigurationsSnapped;
  }
  m.planner->clear();
  res.status = GuideStatus::Solved;
  res.validityChecks = m.checks;
  return res;
}

}  // namespace acyclic
