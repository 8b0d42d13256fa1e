#include "acyclic/io/html_viewer.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "acyclic/core/error.hpp"
#include "acyclic/core/files.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "acyclic/scene/scene.hpp"
#include "io/viewer_page.hpp"

namespace acyclic {

namespace {

const char* kDebianThree = "/usr/share/javascript/three";

nlohmann::json meshJson(const std::string& name, const TriangleMesh& mesh) {
  std::vector<float> v;
  v.reserve(3 * mesh.vertices.size());
  for (const Vec3& p : mesh.vertices)
    for (int k = 0; k < 3; ++k) v.push_back(static_cast<float>(p[k]));
  std::vector<std::uint32_t> t;
  t.reserve(3 * mesh.triangles.size());
  for (const Vec3i& tri : mesh.triangles)
    for (int k = 0; k < 3; ++k) t.push_back(static_cast<std::uint32_t>(tri[k]));
  return {{"name", name}, {"vertices", viewer::base64(v)}, {"triangles", viewer::base64(t)}};
}

nlohmann::json jsonVec3(const Vec3& p) { return nlohmann::json::array({p.x(), p.y(), p.z()}); }

// Makes text safe inside a <script> element: "</" ends the element in HTML, whatever the
// script's type (JSON's "\/" escape is equivalent, so the data stays valid JSON).
std::string escapeScript(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '<' && i + 1 < s.size() && s[i + 1] == '/') {
      out += "<\\/";
      ++i;
    } else {
      out += s[i];
    }
  }
  return out;
}

std::string escapeHtml(const std::string& s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

}  // namespace

std::string findThreeJs(const HtmlViewerOptions& options) {
  std::vector<std::string> tried;
  std::error_code ec;
  if (!options.threeJsPath.empty()) {
    if (std::filesystem::is_regular_file(options.threeJsPath, ec)) return options.threeJsPath;
    throw Error("three.js not found at '" + options.threeJsPath + "' (HtmlViewerOptions::threeJsPath)");
  }
  if (const char* env = std::getenv("ACYCLIC_THREE_JS"); env && *env) {
    if (std::filesystem::is_regular_file(env, ec)) return env;
    throw Error(std::string("three.js not found at '") + env + "' ($ACYCLIC_THREE_JS)");
  }
  for (const char* name : {"three.min.js", "three.js"}) {
    const std::string p = std::string(kDebianThree) + "/" + name;
    if (std::filesystem::is_regular_file(p, ec)) return p;
    tried.push_back(p);
  }
  std::string list;
  for (const std::string& p : tried) list += (list.empty() ? "" : ", ") + p;
  throw Error("three.js not found (tried " + list +
              "): install the Debian package libjs-three or set $ACYCLIC_THREE_JS to three.min.js");
}

namespace {

// three.js, then OrbitControls when it ships with libjs-three next to the build (examples/js,
// UMD: sets THREE.OrbitControls); without it the page still renders, with a fixed camera.
std::string readScripts(const HtmlViewerOptions& options) {
  const std::string threePath = findThreeJs(options);
  std::string scripts = readFile(threePath);
  const auto orbit = std::filesystem::path(threePath).parent_path() / "examples/js/controls/OrbitControls.js";
  std::error_code ec;
  if (std::filesystem::is_regular_file(orbit, ec)) scripts += "\n" + readFile(orbit.string());
  return scripts;
}

// A pose as 7 floats: position, then quaternion x, y, z, w.
void appendPose(std::vector<float>& poses, const Iso3& X) {
  const Quat q(X.linear());
  const Vec3 p = X.translation();
  for (int k = 0; k < 3; ++k) poses.push_back(static_cast<float>(p[k]));
  for (double c : {q.x(), q.y(), q.z(), q.w()}) poses.push_back(static_cast<float>(c));
}

nlohmann::json sceneJson(const Problem& problem) {
  nlohmann::json sceneMeshes = nlohmann::json::array();
  if (problem.scene)
    for (std::size_t i = 0; i < problem.scene->size(); ++i) {
      const Obstacle& o = problem.scene->obstacle(i);
      sceneMeshes.push_back(meshJson(o.name(), o.worldMesh()));
    }
  return sceneMeshes;
}

nlohmann::json contactsJson(const PlanState& s) {
  nlohmann::json contacts = nlohmann::json::array();
  for (const PlanContact& c : s.contacts)
    contacts.push_back({{"limb", c.limb},
                        {"p", jsonVec3(c.placement.translation())},
                        {"n", jsonVec3(c.normal)},
                        {"mu", c.friction},
                        {"obstacle", c.obstacle}});
  return contacts;
}

// A configuration of the robot's size, or bad input naming `field`.
void checkConfiguration(const RobotModel& model, const VecX& q, const std::string& planName, const std::string& field) {
  if (q.size() != model.nq())
    throw InputError(planName, field,
                     "expected " + std::to_string(model.nq()) + " values for robot '" + model.name() + "', got " +
                         std::to_string(q.size()));
}

// The states (root, contacts), each robot geometry's pose in each state (into `poses`), and
// the robot's radius about its root in the first state (at least 0.3 m).
nlohmann::json statesJson(const Problem& problem, const Plan& plan, const std::string& planName,
                          std::vector<float>& poses, double& robotRadius) {
  const RobotModel& model = problem.robot->model;
  const auto& geometries = problem.robot->collision.geometries();
  RobotData kin(model);
  poses.reserve(plan.states.size() * geometries.size() * 7);
  nlohmann::json states = nlohmann::json::array();
  for (std::size_t i = 0; i < plan.states.size(); ++i) {
    const PlanState& s = plan.states[i];
    checkConfiguration(model, s.q, planName, "states[" + std::to_string(i) + "].q");
    forwardKinematics(model, kin, s.q);
    const Vec3 root = s.root.position;
    for (const RobotGeometry& g : geometries) {
      const Iso3 X_WG = kin.X_WF[g.frame] * g.X_FG;
      appendPose(poses, X_WG);
      if (i == 0)
        for (const Vec3& v : g.mesh.vertices) robotRadius = std::max(robotRadius, (X_WG * v - root).norm());
    }
    states.push_back({{"root", jsonVec3(root)},
                      {"broke", s.broke},
                      {"made", s.made},
                      {"robustness", std::isfinite(s.robustness) ? s.robustness : 0.0},
                      {"contacts", contactsJson(s)}});
  }
  return states;
}

// The contacts of state `contactsOf` held by a phase (its `held` limbs), as the states' contacts.
nlohmann::json heldJson(const Plan& plan, const MotionPhase& phase, const std::string& planName,
                        const std::string& field) {
  if (phase.contactsOf < 0 || phase.contactsOf >= static_cast<int>(plan.states.size()))
    throw InputError(planName, field + ".contactsOf", "no state " + std::to_string(phase.contactsOf));
  const PlanState& s = plan.states[static_cast<std::size_t>(phase.contactsOf)];
  PlanState held;
  for (const std::string& limb : phase.held)
    for (const PlanContact& c : s.contacts)
      if (c.limb == limb) held.contacts.push_back(c);
  return contactsJson(held);
}

// The motion's phases (transition, kind, moving limb, held contacts) and, per sample, the index
// of the phase that owns it (-1: none): begin <= k < end, the final sample the last phase's.
nlohmann::json phasesJson(const Plan& plan, const std::string& planName, std::vector<int>& samplePhase) {
  const int n = static_cast<int>(plan.motion.q.size());
  samplePhase.assign(static_cast<std::size_t>(n), -1);
  nlohmann::json phases = nlohmann::json::array();
  for (std::size_t t = 0; t < plan.motion.transitions.size(); ++t) {
    const TransitionMotion& tm = plan.motion.transitions[t];
    for (std::size_t j = 0; j < tm.phases.size(); ++j) {
      const MotionPhase& ph = tm.phases[j];
      const std::string field = "motion.transitions[" + std::to_string(t) + "].phases[" + std::to_string(j) + "]";
      const int index = static_cast<int>(phases.size());
      for (int k = std::max(ph.begin, 0); k < std::min(ph.end, n); ++k)
        samplePhase[static_cast<std::size_t>(k)] = index;
      phases.push_back({{"from", tm.from},
                        {"to", tm.to},
                        {"kind", toString(ph.kind)},
                        {"limb", ph.limb},
                        {"contacts", heldJson(plan, ph, planName, field)}});
    }
  }
  if (n > 0 && !phases.empty() && !plan.motion.transitions.back().phases.empty())
    samplePhase.back() = static_cast<int>(phases.size()) - 1;
  return phases;
}

// The motion (docs/viewer.md, "Motion"): dt, the sample count, each robot geometry's pose at
// each sample (encoded as the states' poses), the phases and each sample's phase.
nlohmann::json motionJson(const Problem& problem, const Plan& plan, const std::string& planName) {
  const RobotModel& model = problem.robot->model;
  const auto& geometries = problem.robot->collision.geometries();
  RobotData kin(model);
  std::vector<float> poses;
  poses.reserve(plan.motion.q.size() * geometries.size() * 7);
  for (std::size_t k = 0; k < plan.motion.q.size(); ++k) {
    checkConfiguration(model, plan.motion.q[k], planName, "motion.q[" + std::to_string(k) + "]");
    forwardKinematics(model, kin, plan.motion.q[k]);
    for (const RobotGeometry& g : geometries) appendPose(poses, kin.X_WF[g.frame] * g.X_FG);
  }
  std::vector<int> samplePhase;
  nlohmann::json phases = phasesJson(plan, planName, samplePhase);
  return {{"dt", plan.motion.dt},           {"samples", plan.motion.q.size()}, {"duration", plan.motion.duration()},
          {"poses", viewer::base64(poses)}, {"phases", std::move(phases)},     {"samplePhase", samplePhase}};
}

// Reachable volumes: meshes once (W0 boxes in their box frame, W^k in the limb-root
// frame), one pose per volume and state: X_WB = X_WR * X_RB, X_WL from the volumes.
nlohmann::json volumesJson(const Problem& problem, const Plan& plan, const std::string& planName,
                           const ReachabilityVolumes& rv, std::vector<float>& volumePoses) {
  nlohmann::json volumes = nlohmann::json::array();
  const std::vector<TrunkBox> boxes = rv.trunk().scaled(problem.parameters.scale);
  for (std::size_t b = 0; b < boxes.size(); ++b) {
    nlohmann::json m = meshJson("W0/" + std::to_string(b), makeBoxMesh(boxes[b].size));
    m["kind"] = "trunk";
    volumes.push_back(std::move(m));
  }
  for (const LimbVolume& l : rv.limbs()) {
    nlohmann::json m = meshJson("W/" + l.limb, l.rom.mesh);
    m["kind"] = "limb";
    volumes.push_back(std::move(m));
  }
  for (const PlanState& s : plan.states) {
    const Iso3 X_WR = s.root.placement();
    if (s.root.extraJoints.size() != rv.extraJointCount())
      throw InputError(planName, "states.root", "extra root joints do not match the reachability volumes");
    for (std::size_t b = 0; b < boxes.size(); ++b)
      appendPose(volumePoses, X_WR * rv.trunk().boxInRoot(b, s.root.extraJoints));
    for (int k = 0; k < rv.limbCount(); ++k) {
      appendPose(volumePoses, rv.limbRootPlacement(k, s.root));
    }
  }
  return volumes;
}

// The page: the template around the title, the scripts and the data.
std::string page(const nlohmann::json& data, const std::string& scripts) {
  const auto& t = viewer::pageTemplate();
  std::string html = t.parts[0];
  html += escapeHtml(data["title"].get<std::string>());
  html += t.parts[1];
  html += escapeScript(scripts);
  html += t.parts[2];
  html += escapeScript(data.dump());
  html += t.parts[3];
  return html;
}

}  // namespace

std::string planToHtml(const Problem& problem, const Plan& plan, const HtmlViewerOptions& options) {
  if (!problem.robot) throw InputError(problem.file, "robot", "the problem has no robot");
  const RobotCollisionModel& collision = problem.robot->collision;
  const std::string planName = plan.problem.empty() ? problem.name : plan.problem;
  if (plan.states.empty()) throw InputError(planName, "states", "the plan has no state to show");

  // three.js first: a missing library is reported before any work.
  const std::string scripts = readScripts(options);

  nlohmann::json data;
  data["title"] = options.title.empty() ? "acyclic: " + planName + " (" + std::to_string(plan.states.size()) +
                                              " states, " + plan.robot + ", " + toString(plan.status) + ")"
                                        : options.title;
  data["showCones"] = options.frictionCones;
  data["showGuide"] = options.guide;
  data["coneHeight"] = options.coneHeight;
  data["scene"] = sceneJson(problem);

  nlohmann::json robotMeshes = nlohmann::json::array();
  for (const RobotGeometry& g : collision.geometries()) robotMeshes.push_back(meshJson(g.name, g.mesh));
  data["robot"] = std::move(robotMeshes);

  std::vector<float> poses;
  double robotRadius = 0.3;
  nlohmann::json states = statesJson(problem, plan, planName, poses, robotRadius);
  nlohmann::json volumes = nlohmann::json::array();
  std::vector<float> volumePoses;
  if (options.volumes) volumes = volumesJson(problem, plan, planName, *options.volumes, volumePoses);
  data["volumes"] = std::move(volumes);
  data["volumePoses"] = viewer::base64(volumePoses);
  data["showVolumes"] = options.showVolumes;
  data["robotRadius"] = robotRadius;
  data["states"] = std::move(states);
  data["poses"] = viewer::base64(poses);
  nlohmann::json guide = nlohmann::json::array();
  for (const RootConfiguration& w : plan.guide.waypoints) guide.push_back(jsonVec3(w.position));
  data["guide"] = std::move(guide);
  if (!plan.motion.empty()) data["motion"] = motionJson(problem, plan, planName);
  return page(data, scripts);
}

void writePlanHtml(const Problem& problem, const Plan& plan, const std::string& path,
                   const HtmlViewerOptions& options) {
  writeFileAtomic(path, planToHtml(problem, plan, options));
}

}  // namespace acyclic
