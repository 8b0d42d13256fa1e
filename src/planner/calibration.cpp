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
#include "acyclic/reachability/reachability_checker.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "acyclic/robot/robot_collision.hpp"
#include "acyclic/scene/robot_scene.hpp"
#include "acyclic/scene/scene_query.hpp"

namespace acyclic {

CalibrationResult calibrate(const Problem& problem, const CalibrationOptions& options) {
  Stopwatch clock;
  if (!problem.robot || !problem.scene) throw InputError(problem.file, "robot", "the problem has no robot or scene");
  for (double s : options.scales)
    if (!(s >= 1.0) || !std::isfinite(s))
      throw InputError("", "scales",
                       "expected values of s >= 1 (1 = the necessary condition), got " + std::to_string(s));
  if (options.scales.empty()) throw InputError("", "scales", "expected at least one value of s");
  if (options.samples < 1)
    throw InputError("", "samples", "expected at least 1 sample, got " + std::to_string(options.samples));
  const RobotDescription& robot = *problem.robot;
  const RobotModel& model = robot.model;
  const Scene& scene = *problem.scene;
  const ProblemParameters& pp = problem.parameters;

  // The planner's set-up: limb volumes and sample databases (caches).
  PlannerOptions po = options.planner;
  po.progress = po.progress || options.progress;
  const std::shared_ptr<const PlannerSetup> setup = Planner(po).prepare(problem);
  const ReachabilityVolumes& volumes = setup->volumes;
  const std::vector<const LimbSampleDatabase*>& databases = setup->databases;
  const ContactGeneratorParameters cp = problem.contactParameters();
  ContactGenerator generator(robot, scene, databases, cp);
  for (int k : problem.limbs) {
    const auto L = static_cast<std::size_t>(k);
    if (L < problem.heuristics.size() && !problem.heuristics[L].empty()) {
      LimbChain chain(model, robot.limbs[L]);
      LimbVector ref;
      chain.get(robot.defaultConfiguration(), ref);
      generator.setHeuristic(k, makeHeuristic(problem.heuristics[L], ref, "", "heuristics"));
    }
  }
  ReachabilityChecker checker(volumes, scene);
  ReachabilityRequest request = problem.reachabilityRequest();
  ReachabilityResult rres;

  // Ground-truth limbs: every required limb, or any one planned limb.
  std::vector<int> required;
  for (const std::string& name : problem.requiredLimbs) required.push_back(robot.limbIndex(name));
  // The trunk: every geometry outside the planned limbs' subtrees.
  std::vector<char> inLimb(static_cast<std::size_t>(robot.collision.ngeometries()), 0);
  for (int k : problem.limbs)
    for (int g : robot.collision.geometriesOfJoints(model.subtree(robot.limbs[static_cast<std::size_t>(k)].rootJoint)))
      inLimb[static_cast<std::size_t>(g)] = 1;
  std::vector<int> trunk;
  for (int g = 0; g < robot.collision.ngeometries(); ++g)
    if (!inLimb[static_cast<std::size_t>(g)]) trunk.push_back(g);
  RobotData data(model);
  RobotCollisionData cdata(robot.collision);
  SceneQueryData sq;
  RobotSceneRequest treq;
  treq.geometries = &trunk;
  RobotSceneResult tres;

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
  ContactResult cres;
  std::vector<LimbContact> contacts, withSupport;
  ContactSet cset;
  StaticEquilibrium lp;
  EquilibriumResult eres;
  VecX q = robot.defaultConfiguration();
  const Vec3 lo = problem.positionBounds.min(), hi = problem.positionBounds.max();
  for (int i = 0; i < options.samples; ++i) {
    Vec3 p, rpy;
    for (int a = 0; a < 3; ++a) p[a] = rng.uniform(lo[a], hi[a]);
    for (int a = 0; a < 3; ++a) rpy[a] = rng.uniform(problem.rpyLower[a], problem.rpyUpper[a]);
    const RootConfiguration root(p, Quat(rotationFromRpy(rpy)), problem.start.extraJoints);

    // Ground truth.
    q = robot.defaultConfiguration();
    setRoot(robot, root, q);
    forwardKinematics(model, data, q);
    cdata.update(model, robot.collision, data);
    bool generated = !(!trunk.empty() && collideRobot(scene, robot.collision, cdata, treq, tres, sq));
    const bool trunkHit = !generated;
    if (trunkHit) ++out.trunkCollisions;
    ContactStatus failure = ContactStatus::Success;  // furthest failure of the limbs tried
    contacts.clear();
    if (generated) {
      // Limbs placed one after the other (limb order), each with the contacts so far in q.
      // The generator's equilibrium test (its only use of the other contacts) is neutralised
      // by a virtual support: a 20 m x 20 m sole 1 m below the COM with friction 10, which
      // holds any configuration. Geometry (IK, support, collisions) is tested as usual.
      forwardKinematics(model, data, q);
      withSupport.assign(1, LimbContact());
      LimbContact& virtualSupport = withSupport.front();
      virtualSupport.type = ContactType::Surface;
      virtualSupport.halfSize = Eigen::Vector2d(10, 10);
      virtualSupport.mu = 10;
      virtualSupport.X_WC.translation() = centerOfMass(model, data) - Vec3(0, 0, 1);
      auto contactFor = [&](int k) {
        ContactRequest req;
        req.configuration = &q;
        req.limb = k;
        req.contacts = &withSupport;
        generator.generate(req, cres);
        if (cres.status != ContactStatus::Success) {
          if (failure == ContactStatus::Success || static_cast<int>(cres.status) > static_cast<int>(failure))
            failure = cres.status;
          return false;
        }
        q = cres.configuration;
        contacts.push_back(cres.contact);
        withSupport.push_back(cres.contact);
        return true;
      };
      if (!required.empty()) {
        for (int k : required) generated = generated && contactFor(k);
      } else {
        bool any = false;
        for (int k : problem.limbs) any = contactFor(k) || any;
        generated = any;
      }
    }
    if (generated) {
      // Not part of the ground truth: is that contact configuration also in static equilibrium?
      forwardKinematics(model, data, q);
      cset.clear();
      for (const LimbContact& c : contacts) addToContactSet(c, cset);
      lp.setContacts(cset);
      EquilibriumRequest ereq;
      ereq.com = centerOfMass(model, data);
      ereq.mass = model.totalMass();
      lp.solve(ereq, eres);
      out.inEquilibrium += robustEnough(eres, pp.robustness);
    }
    out.generated += generated;

    // The condition for every s.
    for (CalibrationRow& row : out.rows) {
      request.scale = row.scale;
      const bool reach = checker.check(root, request, rres);
      if (reach) {
        ++row.inReach;
        row.generatedInReach += generated;
        if (!generated) {
          if (trunkHit)
            ++row.missedTrunkCollision;
          else
            row.missed.record(failure);
        }
      } else {
        ++row.outOfReach;
        row.noneOutOfReach += !generated;
        if (generated) ++(rres.trunkCollision ? row.generatedTrunkCollision : row.generatedNoLimbTouch);
      }
    }
    if (progress && (i + 1) % 64 == 0) progress->update(static_cast<double>(i + 1));
  }
  progress.reset();
  out.seconds = clock.seconds();
  return out;
}

}  // namespace acyclic
