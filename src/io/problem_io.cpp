#include "acyclic/io/problem_io.hpp"

#include <cmath>
#include <filesystem>

#include "acyclic/contact/heuristic.hpp"
#include "acyclic/core/error.hpp"
#include "acyclic/core/files.hpp"
#include "acyclic/core/limits.hpp"
#include "acyclic/core/se3.hpp"
#include "acyclic/guide/guide_planner.hpp"
#include "acyclic/guide/root_path.hpp"
#include "acyclic/reachability/reachability_checker.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "acyclic/robot/robot_description.hpp"
#include "acyclic/scene/scene.hpp"
#include "acyclic/scene/scene_io.hpp"
#include "core/yaml_reader.hpp"
#include "scene/scene_yaml.hpp"

namespace acyclic {
namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

std::string fmt(const Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof(buf), "(%g, %g, %g)", v.x(), v.y(), v.z());
  return buf;
}

int findLimb(const RobotDescription& robot, const std::string& name) {
  for (std::size_t k = 0; k < robot.limbs.size(); ++k)
    if (robot.limbs[k].name == name) return static_cast<int>(k);
  return -1;
}

int limbOrFail(const YamlReader& node, const RobotDescription& robot, const std::string& name) {
  const int k = findLimb(robot, name);
  if (k >= 0) return k;
  std::string names;
  for (const auto& l : robot.limbs) names += (names.empty() ? "" : ", ") + l.name;
  node.fail("unknown limb '" + name + "' of robot " + robot.name + " (limbs: " + names + ")");
}

// Extra root joint values of a root given by a map `extra_joints: {NAME: value}`, starting
// from the robot's default posture.
ExtraRootJoints readExtraJoints(const YamlReader& node, const RobotDescription& robot) {
  const VecX& q = robot.defaultConfiguration();
  ExtraRootJoints extra(static_cast<Eigen::Index>(robot.extraRootJoints.size()));
  for (std::size_t i = 0; i < robot.extraRootJoints.size(); ++i)
    extra[static_cast<Eigen::Index>(i)] = q[robot.model.joint(robot.extraRootJoints[i]).idxQ];
  if (auto m = node.child("extra_joints")) {
    for (const std::string& name : m->keys()) {
      int slot = -1;
      for (std::size_t i = 0; i < robot.extraRootJoints.size(); ++i)
        if (robot.model.joint(robot.extraRootJoints[i]).name == name) slot = static_cast<int>(i);
      const YamlReader v = (*m)[name];
      if (slot < 0) v.fail("'" + name + "' is not an extra root joint of robot " + robot.name);
      extra[slot] = v.asDouble();
    }
  }
  return extra;
}

// A root given as {root: POSE, extra_joints: {...}} or (start only) a full configuration
// {configuration: {posture: NAME, root: POSE, joints: {NAME: value}}}.
RootConfiguration readProblemRoot(const YamlReader& node, const RobotDescription& robot, std::optional<VecX>* full) {
  if (full) {
    node.checkKeys({"root", "extra_joints", "configuration"});
  } else {
    node.checkKeys({"root", "extra_joints"});
  }
  if (full && node.has("configuration")) {
    if (node.has("root") || node.has("extra_joints"))
      node.fail("give either 'configuration' or 'root' (+ 'extra_joints'), not both");
    const YamlReader c = node["configuration"];
    c.checkKeys({"posture", "root", "joints"});
    VecX q = robot.defaultConfiguration();
    if (c.has("posture")) {
      const std::string name = c.getString("posture");
      bool found = false;
      for (const auto& posture : robot.postures)
        if (posture.name == name) {
          q = posture.q;
          found = true;
        }
      if (!found) c["posture"].fail("unknown reference posture '" + name + "' of robot " + robot.name);
    }
    if (c.has("root")) {
      if (!robot.model.hasFloatingBase()) c["root"].fail("robot " + robot.name + " has a fixed base");
      setRootPlacement(robot.model, q, c["root"].asPose());
    }
    if (auto j = c.child("joints")) {
      for (const std::string& name : j->keys()) {
        const YamlReader v = (*j)[name];
        if (!robot.model.hasJoint(name)) v.fail("unknown joint '" + name + "' in robot " + robot.name);
        const Joint& jt = robot.model.joint(robot.model.jointId(name));
        const double value = v.asDouble();
        if (value < jt.lower - 1e-9 || value > jt.upper + 1e-9)
          v.fail("value " + formatNumber(value) + " outside the joint limits [" + formatNumber(jt.lower) + ", " +
                 formatNumber(jt.upper) + "]");
        q[jt.idxQ] = value;
      }
    }
    RootConfiguration r;
    const Iso3 X = rootPlacement(robot.model, q);
    r.position = X.translation();
    r.orientation = Quat(X.linear()).normalized();
    r.extraJoints.resize(static_cast<Eigen::Index>(robot.extraRootJoints.size()));
    for (std::size_t i = 0; i < robot.extraRootJoints.size(); ++i)
      r.extraJoints[static_cast<Eigen::Index>(i)] = q[robot.model.joint(robot.extraRootJoints[i]).idxQ];
    *full = q;
    return r;
  }
  const Iso3 X = node["root"].asPose();
  return RootConfiguration(X.translation(), Quat(X.linear()), readExtraJoints(node, robot));
}

void checkInBounds(const YamlReader& node, const RootConfiguration& r, const Problem& p) {
  if (!p.positionBounds.contains(r.position))
    node.fail("root position " + fmt(r.position) + " is outside the bounds " + fmt(p.positionBounds.min()) + " .. " +
              fmt(p.positionBounds.max()));
  const Vec3 rpy = rpyFromRotation(r.orientation.toRotationMatrix());
  for (int i = 0; i < 3; ++i)
    if (rpy[i] < p.rpyLower[i] - 1e-9 || rpy[i] > p.rpyUpper[i] + 1e-9)
      node.fail("root orientation rpy " + fmt(rpy) + " is outside the rpy bounds " + fmt(p.rpyLower) + " .. " +
                fmt(p.rpyUpper));
}

// A number in [lo, hi] (lo excluded when `open`): every parameter has a documented range
// (docs/problem-format.md), so that no value can make a loop or an allocation unbounded or a
// derived count overflow (resource policy, docs/reliability.md).
double ranged(const YamlReader& params, const char* key, double def, double lo, double hi, bool open = true) {
  if (!params.has(key)) return def;
  const double v = params.getDouble(key);
  if ((open ? !(v > lo) : !(v >= lo)) || v > hi)
    params[key].fail("expected a number in " + std::string(open ? "(" : "[") + formatNumber(lo) + ", " +
                     formatNumber(hi) + "], got " + formatNumber(v));
  return v;
}

int rangedInt(const YamlReader& params, const char* key, int def, int minimum, int maximum) {
  if (!params.has(key)) return def;
  const long long v = params[key].asInt64();
  if (v < minimum || v > maximum)
    params[key].fail("expected an integer in [" + std::to_string(minimum) + ", " + std::to_string(maximum) + "], got " +
                     std::to_string(v));
  return static_cast<int>(v);
}

void readParameters(const YamlReader& n, ProblemParameters& p) {
  n.checkKeys({"scale", "step", "friction", "robustness", "samples", "octree_resolution", "epsilon", "max_tries",
               "time_limit", "guide_time_limit", "max_replans", "seed", "threads", "simplify_guide",
               "validation_resolution", "terrain_orientation", "trunk_limb_links", "key_repairs", "motion"});
  p.scale = n.getDouble("scale", p.scale);
  if (p.scale < 1.0)
    n["scale"].fail("expected s >= 1 (s = 1 is the necessary condition), got " + formatNumber(p.scale));
  if (p.scale > 10.0) n["scale"].fail("expected s <= 10 (paper: 1 to 1.5), got " + formatNumber(p.scale));
  // `step: auto` (also the default): derived from the limbs' reach once they are known (parse()).
  p.autoStep = !n.has("step") || (n["step"].isScalar() && n["step"].asString() == "auto");
  if (!p.autoStep) p.step = ranged(n, "step", p.step, 1e-3, 10.0);
  p.friction = ranged(n, "friction", p.friction, 0.0, 100.0);
  if (n.has("robustness") && n["robustness"].isMap()) {
    // Relative to the robot's weight (resolved against the robot in loadProblem).
    const YamlReader r = n["robustness"];
    r.checkKeys({"fraction_of_weight"});
    if (!r.has("fraction_of_weight")) r.fail("expected {fraction_of_weight: f}, f in [0, 10]");
    p.robustnessFractionOfWeight = ranged(r, "fraction_of_weight", 0.0, 0.0, 10.0, false);
  } else {
    p.robustness = ranged(n, "robustness", p.robustness, 0.0, 1e6, false);
  }
  p.samples = rangedInt(n, "samples", p.samples, 1, limits::kMaxSamples);
  p.octreeResolution = ranged(n, "octree_resolution", p.octreeResolution, 1e-3, 1.0, false);
  p.epsilon = ranged(n, "epsilon", p.epsilon, 0.0, 1.0);
  p.maxTries = rangedInt(n, "max_tries", p.maxTries, 1, limits::kMaxTries);
  p.timeLimit = ranged(n, "time_limit", p.timeLimit, 0.0, limits::kMaxTimeLimit);
  p.guideTimeLimit = ranged(n, "guide_time_limit", p.guideTimeLimit, 0.0, limits::kMaxTimeLimit);
  p.maxReplans = rangedInt(n, "max_replans", p.maxReplans, 0, limits::kMaxReplans);
  if (n.has("seed")) {
    const long long s = n["seed"].asInt64();
    if (s < 0) n["seed"].fail("expected a seed >= 0, got " + std::to_string(s));
    p.seed = static_cast<std::uint64_t>(s);
  }
  p.threads = rangedInt(n, "threads", p.threads, 1, limits::kMaxThreads);
  p.simplifyGuide = n.getBool("simplify_guide", p.simplifyGuide);
  p.validationResolution = ranged(n, "validation_resolution", p.validationResolution, 1e-4, 1.0, false);
  p.terrainOrientation = n.getBool("terrain_orientation", p.terrainOrientation);
  p.trunkLimbLinks = rangedInt(n, "trunk_limb_links", p.trunkLimbLinks, 0, 10);
  p.keyRepairs = rangedInt(n, "key_repairs", p.keyRepairs, 0, 10000);
  p.motion = n.getBool("motion", p.motion);
}

// `edits`: a list of {name, at: {state: K} | {x: X}, remove: [NAME...], move: [{name, pose}...],
// add: [OBSTACLE...]}. Every operation is tried on a copy of the scene as it will be at that
// point, so an unknown or duplicate name is reported here, at its line.
void readEdits(const YamlReader& list, const std::string& baseDir, Problem& p) {
  Scene scene = p.scene->clone();
  int index = 0;
  if (list.size() > static_cast<std::size_t>(limits::kMaxSceneEdits))
    list.fail("more than " + std::to_string(limits::kMaxSceneEdits) + " edits (resource policy, docs/reliability.md)");
  for (const YamlReader& item : list.sequence()) {
    ++index;
    item.checkKeys({"name", "at", "remove", "move", "add"});
    ProblemEdit edit;
    edit.name = item.getString("name", "edit" + std::to_string(index));
    const YamlReader at = item["at"];
    at.checkKeys({"state", "x"});
    if (at.has("state") == at.has("x")) at.fail("give exactly one of 'state' (a state index) or 'x' (a root x)");
    if (at.has("state")) {
      edit.atState = at.getInt("state");
      if (edit.atState < 0) at["state"].fail("expected a state index >= 0");
    } else {
      edit.atX = at.getDouble("x");
    }
    auto apply = [&scene](const YamlReader& node, const SceneEdit& e) {
      try {
        applyEdit(scene, e);
      } catch (const InputError& err) {
        node.fail(err.message());
      }
    };
    if (auto r = item.child("remove"))
      for (const YamlReader& n : r->sequence()) {
        edit.operations.push_back(SceneEdit::remove(n.asString()));
        apply(n, edit.operations.back());
      }
    if (auto m = item.child("move"))
      for (const YamlReader& n : m->sequence()) {
        n.checkKeys({"name", "pose"});
        edit.operations.push_back(SceneEdit::move(n.getString("name"), n["pose"].asPose()));
        apply(n, edit.operations.back());
      }
    if (auto a = item.child("add"))
      for (const YamlReader& n : a->sequence()) {
        edit.operations.push_back(SceneEdit::add(readObstacle(n, baseDir)));
        apply(n, edit.operations.back());
      }
    if (edit.operations.empty()) item.fail("an edit needs at least one of remove, move, add");
    p.edits.push_back(std::move(edit));
  }
}

// `name`: it makes the default output file name (<name>.plan.json) and appears in messages.
void readName(const YamlReader& top, const std::string& file, Problem& p) {
  p.name = top.getString("name", std::filesystem::path(file).stem().string());
  if (top.has("name")) {
    if (p.name.size() > limits::kMaxNameLength)
      top["name"].fail("a name of " + std::to_string(p.name.size()) + " characters, expected at most " +
                       std::to_string(limits::kMaxNameLength));
    if (p.name.empty() || p.name.find_first_of("/\\") != std::string::npos || p.name.find('\0') != std::string::npos)
      top["name"].fail("expected a non-empty name without '/' (it names the output file)");
  }
}

// `robot`: the robot description file (relative to the problem file).
void readRobot(const YamlReader& top, const std::string& file, Problem& p) {
  const YamlReader robotNode = top["robot"];
  const std::string robotPath = resolveRelativeTo(file, robotNode.asString());
  if (const std::string why = whyNotReadable(robotPath); !why.empty())
    robotNode.fail("robot description '" + robotPath + "' " + why);
  p.robot = std::make_shared<const RobotDescription>(loadRobotDescription(robotPath));
}

// `scene` (a scene file) or `obstacles` (inline).
void readScene(const YamlReader& top, const std::string& file, Problem& p) {
  if (top.has("scene") == top.has("obstacles")) top.fail("give exactly one of 'scene' (a scene file) or 'obstacles'");
  if (top.has("scene")) {
    const YamlReader s = top["scene"];
    p.sceneFile = resolveRelativeTo(file, s.asString());
    if (const std::string why = whyNotReadable(p.sceneFile); !why.empty())
      s.fail("scene file '" + p.sceneFile + "' " + why);
    p.scene = std::make_shared<Scene>(loadScene(p.sceneFile));
  } else {
    auto scene = std::make_shared<Scene>();
    readObstacles(top["obstacles"], std::filesystem::path(file).parent_path().string(), *scene);
    p.scene = std::move(scene);
  }
  if (p.scene->empty()) top.fail("the scene has no obstacle: nothing to make contact with");
}

// `limbs`: the planned limbs, by name (default: all of the robot's).
void readLimbs(const YamlReader& top, const RobotDescription& robot, Problem& p) {
  if (auto l = top.child("limbs")) {
    for (const YamlReader& e : l->sequence()) {
      const std::string name = e.asString();
      const int k = limbOrFail(e, robot, name);
      for (int seen : p.limbs)
        if (seen == k) e.fail("limb '" + name + "' listed twice");
      p.limbs.push_back(k);
    }
    if (p.limbs.empty()) l->fail("expected at least one limb");
  } else {
    for (std::size_t k = 0; k < robot.limbs.size(); ++k) p.limbs.push_back(static_cast<int>(k));
  }
}

// `heuristics`: {LIMB: NAME}, over the robot description's.
void readHeuristics(const YamlReader& top, const RobotDescription& robot, Problem& p) {
  for (std::size_t k = 0; k < robot.limbs.size(); ++k) {
    p.heuristics.push_back(robot.limbs[k].heuristic);
    checkHeuristicName(p.heuristics.back(), robot.file, "limbs[" + std::to_string(k) + "].heuristic");
  }
  if (auto h = top.child("heuristics")) {
    for (const std::string& name : h->keys()) {
      const YamlReader v = (*h)[name];
      const int k = limbOrFail(v, robot, name);
      const std::string value = v.asString();
      try {
        checkHeuristicName(value);
      } catch (const InputError& e) {
        v.fail(e.message());
      }
      p.heuristics[static_cast<std::size_t>(k)] = value;
    }
  }
}

// `required_limbs`: [LIMB...].
void readRequiredLimbs(const YamlReader& top, const RobotDescription& robot, Problem& p) {
  if (auto r = top.child("required_limbs")) {
    for (const YamlReader& e : r->sequence()) {
      const std::string name = e.asString();
      limbOrFail(e, robot, name);
      p.requiredLimbs.push_back(name);
    }
  }
}

// `surface_filters`: {LIMB: {max_angle_deg, up}}.
void readSurfaceFilters(const YamlReader& top, const RobotDescription& robot, Problem& p) {
  if (auto f = top.child("surface_filters")) {
    for (const std::string& name : f->keys()) {
      const YamlReader v = (*f)[name];
      limbOrFail(v, robot, name);
      v.checkKeys({"max_angle_deg", "up"});
      SurfaceFilter filter;
      if (v.has("max_angle_deg")) {
        const double a = v.getDouble("max_angle_deg");
        if (a < 0 || a > 180) v["max_angle_deg"].fail("expected an angle in [0, 180] degrees");
        filter.maxAngle = a * kDeg;
      }
      if (v.has("up")) {
        const Vec3 up = v.getVec3("up");
        if (up.norm() < 1e-9) v["up"].fail("expected a non-zero direction");
        filter.up = up.normalized();
      }
      p.surfaceFilters[name] = filter;
    }
  }
}

// `bounds`: of P1. Default the scene's bounds grown by 0.5 m (z up to 2 m above), any yaw,
// roll and pitch within +-pi/2 ... users restrict them (e.g. keep a humanoid upright).
void readBounds(const YamlReader& top, Problem& p) {
  const auto sb = p.scene->bounds();
  p.positionBounds = Eigen::AlignedBox3d(sb.min() - Vec3(0.5, 0.5, 0.0), sb.max() + Vec3(0.5, 0.5, 2.0));
  p.rpyLower = Vec3(-kDeg * 180, -kDeg * 90, -kDeg * 180);
  p.rpyUpper = Vec3(kDeg * 180, kDeg * 90, kDeg * 180);
  if (auto b = top.child("bounds")) {
    b->checkKeys({"position", "rpy"});
    if (auto pos = b->child("position")) {
      pos->checkKeys({"min", "max"});
      const Vec3 lo = pos->getVec3("min"), hi = pos->getVec3("max");
      if ((lo.array() >= hi.array()).any()) pos->fail("expected min < max on every axis");
      if (lo.cwiseAbs().maxCoeff() > limits::kMaxCoordinate || hi.cwiseAbs().maxCoeff() > limits::kMaxCoordinate)
        pos->fail("expected coordinates within +-" + formatNumber(limits::kMaxCoordinate) +
                  " m (resource policy, docs/reliability.md)");
      p.positionBounds = Eigen::AlignedBox3d(lo, hi);
    }
    if (auto rpy = b->child("rpy")) {
      rpy->checkKeys({"min", "max"});
      const Vec3 lo = rpy->getVec3("min"), hi = rpy->getVec3("max");
      if ((lo.array() > hi.array()).any()) rpy->fail("expected min <= max on every axis");
      p.rpyLower = lo;
      p.rpyUpper = hi;
    }
  }
}

// `start` and `goal`, within the bounds and not too many steps apart.
void readStartAndGoal(const YamlReader& top, const RobotDescription& robot, Problem& p) {
  std::optional<VecX> full;
  const YamlReader start = top["start"];
  p.start = readProblemRoot(start, robot, &full);
  if (full) p.startConfiguration = StartConfiguration{*full};
  const YamlReader goal = top["goal"];
  p.goal = readProblemRoot(goal, robot, nullptr);
  checkInBounds(start, p.start, p);
  checkInBounds(goal, p.goal, p);
  // Derived count: a guide is at least as long as the straight start-goal segment, so its key
  // configurations (length / step) are at least this many (the guide checks the real count).
  const double keys = rootDistance(p.start, p.goal) / (RootDistanceWeights{}.translation * p.parameters.step);
  if (!(keys <= limits::kMaxKeyConfigurations))
    top.fail("parameters.step " + formatNumber(p.parameters.step) + " makes more than " +
             std::to_string(limits::kMaxKeyConfigurations) +
             " key configurations from start to goal (resource policy, docs/reliability.md)");
}

// W0 with the upper limbs (parameters.trunk_limb_links): this problem's own copy of the
// description.
void addTrunkLimbLinks(Problem& p) {
  const std::shared_ptr<const RobotDescription> original = p.robot;
  auto extended = std::make_shared<RobotDescription>(*original);
  addLimbLinksToTrunk(*extended, p.limbs, p.parameters.trunkLimbLinks);
  p.robot = std::move(extended);
}

Problem parse(const YamlReader& top, const std::string& file) {
  top.checkKeys({"name", "robot", "scene", "obstacles", "limbs", "start", "goal", "bounds", "parameters", "heuristics",
                 "required_limbs", "surface_filters", "edits"});
  Problem p;
  p.file = file;
  readName(top, file, p);
  readRobot(top, file, p);
  const RobotDescription& robot = *p.robot;
  readScene(top, file, p);
  readLimbs(top, robot, p);
  readHeuristics(top, robot, p);
  readRequiredLimbs(top, robot, p);
  readSurfaceFilters(top, robot, p);
  readBounds(top, p);
  if (auto params = top.child("parameters")) readParameters(*params, p.parameters);
  if (p.parameters.robustnessFractionOfWeight >= 0)
    p.parameters.robustness =
        p.parameters.robustnessFractionOfWeight * robot.model.totalMass() * 9.81;  // |EquilibriumRequest::gravity|
  readStartAndGoal(top, robot, p);
  if (auto e = top.child("edits")) readEdits(*e, std::filesystem::path(file).parent_path().string(), p);
  if (p.parameters.autoStep) p.parameters.step = autoStep(robot, p.limbs, p.reachabilityRequest().filters);
  // `robot` stays valid until the copy replaces it (the original is kept alive until then).
  if (p.parameters.trunkLimbLinks > 0) addTrunkLimbLinks(p);
  try {
    validate(p);  // what the loader did not check field by field (one rule for files and code)
  } catch (const InputError& e) {
    top.fail(e.field() + ": " + e.message());
  }
  return p;
}

}  // namespace

Problem loadProblem(const std::string& path) { return parse(YamlReader::fromFile(path), path); }

Problem loadProblemFromString(const std::string& text, const std::string& name) {
  return parse(YamlReader::fromString(text, name), name);
}

}  // namespace acyclic
