#include "acyclic/planner/calibration.hpp"

#include <cmath>
#include <optional>

#include "acyclic/contact/contact_generator.hpp"
#include "acyclic/contact/limb_kinematics.hpp"
#include "acyclic/contact/limb_sample_database.hpp"
#include "acyclic/contact/state.hpp"
#include "acyclic/core/error.hpp"
#include "acyclic/core/log.hpp"
#include "acyclic/core/progress.hpp"
#include "acyclic/core/rng.hpp"
#include "acyclic/core/se3.hpp"
#include "acyclic/core/stopwatch.hpp"
#include "acyclic/planner/planner_setup.hpp"
#include "acyclic/reachability/reachability_checker.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "acyclic/robot/self_collision.hpp"
#include "acyclic/scene/robot_scene.hpp"
#include "acyclic/scene/scene_query.hpp"

namespace acyclic {

namespace {

// (The problem itself is validated by Planner::prepare.)
void checkOptions(const CalibrationOptions& options) {
  for (double s : options.scales)
    if (!(s >= 1.0) || !std::isfinite(s))
      throw InputError("", "scales",
                       "expected values of s >= 1 (1 = the necessary condition), got " + std::to_string(s));
  if (options.scales.empty()) throw InputError("", "scales", "expected at least one value of s");
  if (options.samples < 1)
    throw InputError("", "samples", "expected at least 1 sample, got " + std::to_string(options.samples));
}

// The ground truth of one root placement: can contacts be generated there?
struct Truth {
  bool generated = false;
  bool trunkHit = false;
  ContactStatus failure = ContactStatus::Success;  // furthest failure of the limbs tried
};

// Everything one calibration run reuses from sample to sample.
struct Calibrator {
  const Problem& problem;
  const RobotDescription& robot;
  const RobotModel& model;
  const Scene& scene;
  std::shared_ptr<const PlannerSetup> setup;
  ContactGenerator generator;
  ReachabilityChecker checker;
  ReachabilityRequest request;
  ReachabilityResult rres;
  std::vector<int> required;  // ground-truth limbs: every required limb, or any one planned limb
  std::vector<int> trunk;     // every geometry outside the planned limbs' subtrees
  RobotData data;
  RobotCollisionData cdata;
  SceneQueryData sq;
  RobotSceneRequest treq;
  RobotSceneResult tres;
  ContactResult cres;
  std::vector<LimbContact> contacts, withSupport;
  ContactSet cset;
  StaticEquilibrium lp;
  EquilibriumResult eres;
  VecX q;

  Calibrator(const Problem& p, std::shared_ptr<const PlannerSetup> s)
      : problem(p),
        robot(*p.robot),
        model(robot.model),
        scene(*p.scene),
        setup(std::move(s)),
        generator(robot, scene, setup->databases, p.contactParameters()),
        checker(setup->volumes, scene),
        request(p.reachabilityRequest()),
        data(model),
        cdata(robot.collision),
        q(robot.defaultConfiguration()) {
    for (int k : problem.limbs) {
      const auto L = static_cast<std::size_t>(k);
      if (L < problem.heuristics.size() && !problem.heuristics[L].empty()) {
        LimbChain chain(model, robot.limbs[L]);
        LimbVector ref;
        chain.get(robot.defaultConfiguration(), ref);
        generator.setHeuristic(k, makeHeuristic(problem.heuristics[L], ref, "", "heuristics"));
      }
    }
    for (const std::string& name : problem.requiredLimbs) required.push_back(robot.limbIndex(name));
    std::vector<char> inLimb(static_cast<std::size_t>(robot.collision.ngeometries()), 0);
    for (int k : problem.limbs)
      for (int g :
           robot.collision.geometriesOfJoints(model.subtree(robot.limbs[static_cast<std::size_t>(k)].rootJoint)))
        inLimb[static_cast<std::size_t>(g)] = 1;
    for (int g = 0; g < robot.collision.ngeometries(); ++g)
      if (!inLimb[static_cast<std::size_t>(g)]) trunk.push_back(g);
    treq.geometries = &trunk;
  }

  // Limb k's contact from the configuration so far; false (and the furthest failure kept) when
  // none is generated.
  bool contactFor(int k, Truth& t) {
    ContactRequest req;
    req.configuration = &q;
    req.limb = k;
    req.contacts = &withSupport;
    generator.generate(req, cres);
    if (cres.status != ContactStatus::Success) {
      if (t.failure == ContactStatus::Success || static_cast<int>(cres.status) > static_cast<int>(t.failure))
        t.failure = cres.status;
      return false;
    }
    q = cres.configuration;
    contacts.push_back(cres.contact);
    withSupport.push_back(cres.contact);
    return true;
  }

  // Trunk collision-free, then the limbs placed one after the other (limb order), each with the
  // contacts so far in q. The generator's equilibrium test (its only use of the other contacts)
  // is neutralised by a virtual support: a 20 m x 20 m sole 1 m below the COM with friction
  // 10, which holds any configuration. Geometry (IK, support, collisions) is tested as usual.
  Truth groundTruth(const RootConfiguration& root) {
    Truth t;
    q = robot.defaultConfiguration();
    setRoot(robot, root, q);
    forwardKinematics(model, data, q);
    cdata.update(model, robot.collision, data);
    t.generated = !(!trunk.empty() && collideRobot(scene, robot.collision, cdata, treq, tres, sq));
    t.trunkHit = !t.generated;
    contacts.clear();
    if (!t.generated) return t;
    forwardKinematics(model, data, q);
    withSupport.assign(1, LimbContact());
    LimbContact& virtualSupport = withSupport.front();
    virtualSupport.type = ContactType::Surface;
    virtualSupport.halfSize = Eigen::Vector2d(10, 10);
    virtualSupport.mu = 10;
    virtualSupport.X_WC.translation() = centerOfMass(model, data) - Vec3(0, 0, 1);
    if (!required.empty()) {
      for (int k : required) t.generated = t.generated && contactFor(k, t);
    } else {
      bool any = false;
      for (int k : problem.limbs) any = contactFor(k, t) || any;
      t.generated = any;
    }
    return t;
  }

  // Not part of the ground truth: is the generated contact configuration also in static
  // equilibrium?
  bool inEquilibrium() {
    forwardKinematics(model, data, q);
    cset.clear();
    for (const LimbContact& c : contacts) addToContactSet(c, cset);
    lp.setContacts(cset);
    EquilibriumRequest ereq;
    ereq.com = centerOfMass(model, data);
    ereq.mass = model.totalMass();
    lp.solve(ereq, eres);
    return robustEnough(eres, problem.parameters.robustness);
  }

  // The condition for every s against the ground truth.
  void score(const RootConfiguration& root, const Truth& t, std::vector<CalibrationRow>& rows) {
    for (CalibrationRow& row : rows) {
      request.scale = row.scale;
      const bool reach = checker.check(root, request, rres);
      if (reach) {
        ++row.inReach;
        row.generatedInReach += t.generated;
        if (!t.generated) {
          if (t.trunkHit)
            ++row.missedTrunkCollision;
          else
            row.missed.record(t.failure);
        }
      } else {
        ++row.outOfReach;
        row.noneOutOfReach += !t.generated;
        if (t.generated) ++(rres.trunkCollision ? row.generatedTrunkCollision : row.generatedNoLimbTouch);
      }
    }
  }
};

}  // namespace

CalibrationResult calibrate(const Problem& problem, const CalibrationOptions& options) {
  Stopwatch clock;
  checkOptions(options);
  // The planner's set-up: limb volumes and sample databases (caches).
  PlannerOptions po = options.planner;
  po.progress = po.progress || options.progress;
  Calibrator c(problem, Planner(po).prepare(problem));

  CalibrationResult out;
  out.problem = problem.name;
  out.samples = options.samples;
  out.seed = options.seed;
  for (double s : options.scales) {
    CalibrationRow row;
    row.scale = s;
    out.rows.push_back(row);
  }
  Rng rng(options.seed);
  std::optional<ProgressStage> progress;
  if (options.progress) progress.emplace("calibrate " + problem.name, static_cast<double>(options.samples));
  const Vec3 lo = problem.positionBounds.min(), hi = problem.positionBounds.max();
  for (int i = 0; i < options.samples; ++i) {
    Vec3 p, rpy;
    for (int a = 0; a < 3; ++a) p[a] = rng.uniform(lo[a], hi[a]);
    for (int a = 0; a < 3; ++a) rpy[a] = rng.uniform(problem.rpyLower[a], problem.rpyUpper[a]);
    const RootConfiguration root(p, Quat(rotationFromRpy(rpy)), problem.start.extraJoints);
    const Truth t = c.groundTruth(root);
    if (t.trunkHit) ++out.trunkCollisions;
    if (t.generated) out.inEquilibrium += c.inEquilibrium();
    out.generated += t.generated;
    c.score(root, t, out.rows);
    if (progress && (i + 1) % 64 == 0) progress->update(static_cast<double>(i + 1));
  }
  progress.reset();
  out.seconds = clock.seconds();
  return out;
}

}  // namespace acyclic
