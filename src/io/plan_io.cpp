#include "acyclic/io/plan_io.hpp"

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "acyclic/core/error.hpp"
#include "acyclic/core/files.hpp"
#include "acyclic/core/limits.hpp"
#include "acyclic/core/se3.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "acyclic/robot/robot_description.hpp"

namespace acyclic {
namespace {

using Json = nlohmann::ordered_json;  // keys in insertion order: stable, readable output

Json vec(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json pose(const Vec3& p, const Quat& q) {
  Json j;
  j["xyz"] = vec(p);
  j["quaternion"] = Json::array({q.x(), q.y(), q.z(), q.w()});
  return j;
}

Json root(const RootConfiguration& r) {
  Json j = pose(r.position, r.orientation);
  Json e = Json::array();
  for (Eigen::Index i = 0; i < r.extraJoints.size(); ++i) e.push_back(r.extraJoints[i]);
  j["extra_joints"] = e;
  return j;
}

Json configuration(const VecX& q, const RobotModel& model) {
  Json j;
  if (model.hasFloatingBase()) {
    const Iso3 X = rootPlacement(model, q);
    j["root"] = pose(X.translation(), Quat(q[6], q[3], q[4], q[5]));
  }
  Json joints;
  for (int i = 1; i < model.njoints(); ++i) {
    const Joint& jt = model.joint(i);
    if (jt.nq == 1) joints[jt.name] = q[jt.idxQ];
  }
  j["joints"] = joints;
  return j;
}

// Reads JSON with errors that name the file and the field path.
class Reader {
 public:
  Reader(const Json& j, const std::string& file, std::string path) : j_(j), file_(file), path_(std::move(path)) {}
  [[noreturn]] void fail(const std::string& msg) const { throw InputError(file_, path_, msg); }
  Reader operator[](const std::string& key) const {
    if (!j_.is_object()) fail("expected an object");
    auto it = j_.find(key);
    const std::string p = path_.empty() ? key : path_ + "." + key;
    if (it == j_.end()) throw InputError(file_, p, "missing required field");
    return Reader(*it, file_, p);
  }
  bool has(const std::string& key) const { return j_.is_object() && j_.contains(key) && !j_.at(key).is_null(); }
  Reader at(std::size_t i) const {
    if (!j_.is_array()) fail("expected an array");
    if (i >= j_.size()) fail("expected at least " + std::to_string(i + 1) + " elements");
    return Reader(j_[i], file_, path_ + "[" + std::to_string(i) + "]");
  }
  /// Elements of an array (fails unless it is one).
  std::size_t arraySize() const {
    if (!j_.is_array()) fail("expected an array");
    return j_.size();
  }
  bool isArray() const { return j_.is_array(); }
  const Json& json() const { return j_; }
  double number() const {
    if (!j_.is_number()) fail("expected a number");
    const double v = j_.get<double>();
    if (!std::isfinite(v)) fail("expected a finite number");
    return v;
  }
  std::string string() const {
    if (!j_.is_string()) fail("expected a string");
    return j_.get<std::string>();
  }
  std::vector<double> numbers(int n) const {
    if (!j_.is_array() || (n >= 0 && static_cast<int>(j_.size()) != n))
      fail(n >= 0 ? "expected an array of " + std::to_string(n) + " numbers" : "expected an array of numbers");
    std::vector<double> out;
    for (std::size_t i = 0; i < j_.size(); ++i) out.push_back(at(i).number());
    return out;
  }
  Vec3 vec3() const {
    const auto v = numbers(3);
    return Vec3(v[0], v[1], v[2]);
  }
  Quat quat() const {
    const auto v = numbers(4);
    const Vec4 c(v[0], v[1], v[2], v[3]);
    if (std::abs(c.norm() - 1.0) > 1e-6) fail("expected a unit quaternion [x, y, z, w]");
    return quatFromXyzw(c / c.norm());
  }
  void eachKey(const std::function<void(const std::string&, const Reader&)>& f) const {
    if (!j_.is_object()) fail("expected an object");
    for (auto it = j_.begin(); it != j_.end(); ++it) f(it.key(), (*this)[it.key()]);
  }

 private:
  const Json& j_;
  const std::string& file_;
  std::string path_;
};

RootConfiguration readRoot(const Reader& r) {
  RootConfiguration c;
  c.position = r["xyz"].vec3();
  c.orientation = r["quaternion"].quat();
  const auto e = r["extra_joints"].numbers(-1);
  if (e.size() > static_cast<std::size_t>(kMaxExtraRootJoints)) r["extra_joints"].fail("too many extra root joints");
  c.extraJoints.resize(static_cast<Eigen::Index>(e.size()));
  for (std::size_t i = 0; i < e.size(); ++i) c.extraJoints[static_cast<Eigen::Index>(i)] = e[i];
  return c;
}

VecX readConfiguration(const Reader& r, const RobotModel& model) {
  VecX q = neutralConfiguration(model);
  if (model.hasFloatingBase()) {
    const Reader root = r["root"];
    setRootPlacement(model, q, makeIso(root["xyz"].vec3(), root["quaternion"].quat()));
  }
  std::vector<char> seen(static_cast<std::size_t>(model.njoints()), 0);
  r["joints"].eachKey([&](const std::string& name, const Reader& v) {
    if (!model.hasJoint(name)) v.fail("unknown joint '" + name + "' of robot " + model.name());
    const int id = model.jointId(name);
    q[model.joint(id).idxQ] = v.number();
    seen[static_cast<std::size_t>(id)] = 1;
  });
  for (int i = 1; i < model.njoints(); ++i)
    if (model.joint(i).nq == 1 && !seen[static_cast<std::size_t>(i)])
      r["joints"].fail("missing joint '" + model.joint(i).name + "'");
  return q;
}

// The motion section: one line per sample (q in the model's layout, named by `configuration`)
// and per transition, so a long motion stays a readable, compact file.
std::string motionToJson(const Motion& motion, const RobotModel& model) {
  Json names = Json::array();
  for (int i = 0; i < model.nq(); ++i) names.push_back(model.qName(i));
  std::string out = " {\n  \"dt\": " + Json(motion.dt).dump() + ",\n  \"duration\": " + Json(motion.duration()).dump() +
                    ",\n  \"configuration\": " + names.dump() + ",\n  \"transitions\": [";
  for (std::size_t t = 0; t < motion.transitions.size(); ++t) {
    const TransitionMotion& tm = motion.transitions[t];
    Json jt;
    jt["from"] = tm.from;
    jt["to"] = tm.to;
    jt["begin"] = tm.begin;
    jt["end"] = tm.end;
    jt["planned"] = tm.planned;
    Json phases = Json::array();
    for (const MotionPhase& ph : tm.phases) {
      Json jp;
      jp["kind"] = toString(ph.kind);
      jp["begin"] = ph.begin;
      jp["end"] = ph.end;
      jp["limb"] = ph.limb.empty() ? Json(nullptr) : Json(ph.limb);
      jp["held"] = ph.held;
      jp["contacts_of"] = ph.contactsOf;
      phases.push_back(jp);
    }
    jt["phases"] = phases;
    out += (t ? ",\n   " : "\n   ") + jt.dump();
  }
  out += "\n  ],\n  \"q\": [";
  for (std::size_t k = 0; k < motion.q.size(); ++k) {
    Json row = Json::array();
    for (Eigen::Index i = 0; i < motion.q[k].size(); ++i) row.push_back(motion.q[k][i]);
    out += (k ? ",\n   " : "\n   ") + row.dump();
  }
  return out + "\n  ]\n }";
}

}  // namespace

std::string planToJson(const Plan& plan, const RobotModel& model) {
  Json j;
  j["format"] = "acyclic-plan";
  j["version"] = 1;
  j["problem"] = plan.problem;
  j["problem_file"] = plan.problemFile;
  j["robot"] = plan.robot;
  j["seed"] = plan.seed;
  j["status"] = toString(plan.status);
  Json states = Json::array();
  for (std::size_t i = 0; i < plan.states.size(); ++i) {
    const PlanState& s = plan.states[i];
    Json js;
    js["index"] = i;
    js["root"] = root(s.root);
    js["q"] = configuration(s.q, model);
    js["com"] = vec(s.com);
    // +inf (LP unbounded: the contacts can take any internal force, e.g. a hand pushing
    // against a rail while the feet push back) is written as null: JSON has no infinity.
    js["b0"] = std::isfinite(s.b0) ? Json(s.b0) : Json(nullptr);
    js["robustness"] = std::isfinite(s.robustness) ? Json(s.robustness) : Json(nullptr);
    Json inContact = Json::array();
    Json patches = Json::object();
    for (const PlanContact& c : s.contacts) {
      inContact.push_back(c.limb);
      Json p;
      p["placement"] = pose(c.placement.translation(), Quat(c.placement.linear()).normalized());
      p["normal"] = vec(c.normal);
      p["friction"] = c.friction;
      p["obstacle"] = c.obstacle;
      patches[c.limb] = p;
    }
    js["effectors_in_contact"] = inContact;
    js["contact_patches"] = patches;
    js["broke"] = s.broke.empty() ? Json(nullptr) : Json(s.broke);
    js["made"] = s.made.empty() ? Json(nullptr) : Json(s.made);
    states.push_back(js);
  }
  j["states"] = states;
  Json guide;
  Json wps = Json::array();
  for (const auto& w : plan.guide.waypoints) wps.push_back(root(w));
  guide["waypoints"] = wps;
  Json keys = Json::array();
  for (const auto& k : plan.keyConfigurations) keys.push_back(root(k));
  guide["key_configurations"] = keys;
  j["guide"] = guide;
  Json counters = Json::object();
  for (const auto& [k, v] : plan.counters) counters[k] = v;
  j["counters"] = counters;
  if (!plan.diagnostics.empty()) {
    Json d = Json::object();
    for (const auto& [k, v] : plan.diagnostics) d[k] = v;
    j["diagnostics"] = d;
  }
  // Last, and the only part that differs between two runs of the same problem and seed.
  Json timings = Json::object();
  for (const auto& [k, v] : plan.timings) timings[k] = v;
  j["timings"] = timings;
  std::string text = j.dump(1);
  if (!plan.motion.empty()) {  // after the timings (an object's last member), written compactly
    text.pop_back();           // the closing brace
    text += ",\n \"motion\":" + motionToJson(plan.motion, model) + "\n}";
  }
  return text + "\n";
}

void writePlan(const Plan& plan, const RobotModel& model, const std::string& path) {
  writeFileAtomic(path, planToJson(plan, model));
}

void writePlan(const Plan& plan, const Problem& problem, const std::string& path) {
  writePlan(plan, problem.robot->model, path);
}

namespace {

// `format` and `version`: an acyclic plan, format version 1.
void checkFormat(const Json& j, const Reader& r) {
  if (!j.is_object()) r.fail("expected a plan object");
  if (!r.has("format") || r["format"].string() != "acyclic-plan") r.fail("not an acyclic plan (format field)");
  // Version 1 is the only format there is: a plan of another version is not read as one.
  if (r.has("version")) {
    const Json& v = r["version"].json();
    if (!v.is_number_integer() || v.get<long long>() != 1)
      r["version"].fail("unsupported plan format version " + quoteCapped(v.dump(), 40) + ", expected 1");
  }
}

// `problem`, `problem_file`, `robot` (the model's), `seed`, `status`.
void readHeader(const Reader& r, const RobotModel& model, Plan& p) {
  p.problem = r["problem"].string();
  p.problemFile = r.has("problem_file") ? r["problem_file"].string() : "";
  p.robot = r["robot"].string();
  if (p.robot != model.name() && p.robot != "")
    r["robot"].fail("plan is for robot '" + p.robot + "', the problem's robot is '" + model.name() + "'");
  // The seed is a 64-bit integer, written exactly: read it as one (through a double, a seed
  // above 2^53 would change and one above 2^64 would not convert).
  const Json& seed = r["seed"].json();
  if (!seed.is_number_unsigned()) r["seed"].fail("expected an integer seed >= 0");
  p.seed = seed.get<std::uint64_t>();
  const std::string status = r["status"].string();
  if (!parse(status, p.status))
    r["status"].fail("unknown plan status '" + quoteCapped(status, 40) + "', expected one of: " + planStatusNames());
}

// effectors_in_contact repeats the keys of contact_patches: a plan where they disagree
// (a limb listed without a patch, or twice) is not a plan acyclic wrote.
void checkEffectorsInContact(const Reader& s, const PlanState& st) {
  const Reader list = s["effectors_in_contact"];
  std::vector<std::string> names;
  for (std::size_t k = 0; k < list.arraySize(); ++k) {
    const std::string name = list.at(k).string();
    for (const std::string& seen : names)
      if (seen == name) list.at(k).fail("limb '" + quoteCapped(name, 100) + "' listed twice");
    bool patch = false;
    for (const PlanContact& c : st.contacts) patch |= c.limb == name;
    if (!patch) list.at(k).fail("limb '" + quoteCapped(name, 100) + "' has no entry in contact_patches");
    names.push_back(name);
  }
  if (names.size() != st.contacts.size())
    list.fail("lists " + std::to_string(names.size()) + " limbs, contact_patches has " +
              std::to_string(st.contacts.size()));
}

// One entry of `states`.
PlanState readState(const Reader& s, const RobotModel& model) {
  PlanState st;
  st.root = readRoot(s["root"]);
  st.q = readConfiguration(s["q"], model);
  st.com = s["com"].vec3();
  st.b0 = s.has("b0") ? s["b0"].number() : std::numeric_limits<double>::infinity();
  st.robustness = s.has("robustness") ? s["robustness"].number() : std::numeric_limits<double>::infinity();
  s["contact_patches"].eachKey([&](const std::string& limb, const Reader& c) {
    PlanContact pc;
    pc.limb = limb;
    pc.placement = makeIso(c["placement"]["xyz"].vec3(), c["placement"]["quaternion"].quat());
    pc.normal = c["normal"].vec3();
    if (pc.normal.norm() < 1e-9) c["normal"].fail("expected a non-zero normal");
    pc.normal.normalize();
    pc.friction = c["friction"].number();
    pc.obstacle = c.has("obstacle") ? c["obstacle"].string() : "";
    st.contacts.push_back(pc);
  });
  if (s.has("effectors_in_contact")) checkEffectorsInContact(s, st);
  st.broke = s.has("broke") ? s["broke"].string() : "";
  st.made = s.has("made") ? s["made"].string() : "";
  return st;
}

// `guide`: {waypoints, key_configurations}.
void readGuide(const Reader& g, Plan& p) {
  const Reader w = g["waypoints"];
  const Reader k = g["key_configurations"];
  for (const Reader* list : {&w, &k})
    if (list->arraySize() > static_cast<std::size_t>(limits::kMaxKeyConfigurations))
      list->fail("more than " + std::to_string(limits::kMaxKeyConfigurations) +
                 " entries (resource policy, docs/reliability.md)");
  for (std::size_t i = 0; i < w.arraySize(); ++i) p.guide.waypoints.push_back(readRoot(w.at(i)));
  for (std::size_t i = 0; i < k.arraySize(); ++i) p.keyConfigurations.push_back(readRoot(k.at(i)));
}

int readIndex(const Reader& r, int upper) {
  const double v = r.number();
  if (v != std::floor(v) || v < 0 || v > upper) r.fail("expected an integer in [0, " + std::to_string(upper) + "]");
  return static_cast<int>(v);
}

MotionPhase readPhase(const Reader& r, int samples, int states) {
  MotionPhase ph;
  const std::string kind = r["kind"].string();
  bool known = false;
  for (MotionPhaseKind k :
       {MotionPhaseKind::Shift, MotionPhaseKind::Lift, MotionPhaseKind::Swing, MotionPhaseKind::Land})
    if (kind == toString(k)) {
      ph.kind = k;
      known = true;
    }
  if (!known) r["kind"].fail("expected 'shift', 'lift', 'swing' or 'land', got '" + quoteCapped(kind, 40) + "'");
  ph.begin = readIndex(r["begin"], samples);
  ph.end = readIndex(r["end"], samples);
  if (ph.end < ph.begin) r["end"].fail("expected end >= begin");
  ph.limb = r.has("limb") ? r["limb"].string() : "";
  const Reader held = r["held"];
  for (std::size_t i = 0; i < held.arraySize(); ++i) ph.held.push_back(held.at(i).string());
  ph.contactsOf = readIndex(r["contacts_of"], states);
  return ph;
}

// The motion section (docs/plan-format.md, "Motion").
void readMotion(const Reader& r, const RobotModel& model, Plan& p) {
  Motion& m = p.motion;
  m.dt = r["dt"].number();
  if (!(m.dt > 0)) r["dt"].fail("expected a time step > 0 s");
  const Reader names = r["configuration"];
  if (names.arraySize() != static_cast<std::size_t>(model.nq()))
    names.fail("expected the " + std::to_string(model.nq()) + " configuration names of robot " + model.name());
  for (int i = 0; i < model.nq(); ++i)
    if (names.at(static_cast<std::size_t>(i)).string() != model.qName(i))
      names.at(static_cast<std::size_t>(i)).fail("expected '" + model.qName(i) + "'");
  const Reader q = r["q"];
  if (q.arraySize() > static_cast<std::size_t>(limits::kMaxMotionSamples))
    q.fail("more than " + std::to_string(limits::kMaxMotionSamples) +
           " samples (resource policy, docs/reliability.md)");
  for (std::size_t k = 0; k < q.arraySize(); ++k) {
    const auto v = q.at(k).numbers(model.nq());
    m.q.push_back(Eigen::Map<const VecX>(v.data(), model.nq()));
  }
  const int samples = static_cast<int>(m.q.size()), states = static_cast<int>(p.states.size());
  const Reader ts = r["transitions"];
  for (std::size_t t = 0; t < ts.arraySize(); ++t) {
    const Reader jt = ts.at(t);
    TransitionMotion tm;
    tm.from = readIndex(jt["from"], states);
    tm.to = readIndex(jt["to"], states);
    tm.begin = readIndex(jt["begin"], samples);
    tm.end = readIndex(jt["end"], samples);
    tm.planned = jt.has("planned") && jt["planned"].json().is_boolean() && jt["planned"].json().get<bool>();
    const Reader phases = jt["phases"];
    for (std::size_t i = 0; i < phases.arraySize(); ++i) tm.phases.push_back(readPhase(phases.at(i), samples, states));
    m.transitions.push_back(std::move(tm));
  }
}

}  // namespace

Plan readPlanFromString(const std::string& text, const std::string& name, const RobotModel& model) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::exception& e) {  // parse_error, and out_of_range for a number such as 1e400
    throw InputError(name, "", std::string("malformed JSON: ") + e.what());
  }
  const Reader r(j, name, "");
  checkFormat(j, r);
  Plan p;
  readHeader(r, model, p);
  const Reader states = r["states"];
  if (!states.isArray()) states.fail("expected an array of states");
  if (states.arraySize() > static_cast<std::size_t>(limits::kMaxPlanStates))
    states.fail("more than " + std::to_string(limits::kMaxPlanStates) +
                " states (resource policy, docs/reliability.md)");
  for (std::size_t i = 0; i < states.arraySize(); ++i) p.states.push_back(readState(states.at(i), model));
  if (r.has("guide")) readGuide(r["guide"], p);
  if (r.has("counters"))
    r["counters"].eachKey([&](const std::string& k, const Reader& v) { p.counters[k] = v.number(); });
  if (r.has("diagnostics"))
    r["diagnostics"].eachKey([&](const std::string& k, const Reader& v) { p.diagnostics[k] = v.string(); });
  if (r.has("timings")) r["timings"].eachKey([&](const std::string& k, const Reader& v) { p.timings[k] = v.number(); });
  if (r.has("motion")) readMotion(r["motion"], model, p);
  return p;
}

Plan readPlan(const std::string& path, const RobotModel& model) {
  return readPlanFromString(readFile(path), path, model);
}

Plan readPlan(const std::string& path, const Problem& problem) {
  if (!problem.robot) throw InputError(problem.file, "robot", "the problem has no robot");
  const Plan plan = readPlan(path, problem.robot->model);
  const auto n = static_cast<Eigen::Index>(problem.robot->extraRootJoints.size());
  auto check = [&](const RootConfiguration& r, const std::string& field) {
    if (r.extraJoints.size() != n)
      throw InputError(path, field + ".extra_joints",
                       "expected " + std::to_string(n) + " values (the extra root joints of robot " +
                           problem.robot->name + "), got " + std::to_string(r.extraJoints.size()));
  };
  for (std::size_t i = 0; i < plan.states.size(); ++i)
    check(plan.states[i].root, "states[" + std::to_string(i) + "].root");
  for (std::size_t i = 0; i < plan.guide.waypoints.size(); ++i)
    check(plan.guide.waypoints[i], "guide.waypoints[" + std::to_string(i) + "]");
  for (std::size_t i = 0; i < plan.keyConfigurations.size(); ++i)
    check(plan.keyConfigurations[i], "guide.key_configurations[" + std::to_string(i) + "]");
  // Every limb named by a state is one of the robot's limbs.
  auto isLimb = [&](const std::string& name) {
    for (const Limb& l : problem.robot->limbs)
      if (l.name == name) return true;
    return false;
  };
  std::string names;
  for (const Limb& l : problem.robot->limbs) names += (names.empty() ? "" : ", ") + l.name;
  for (std::size_t i = 0; i < plan.states.size(); ++i) {
    const PlanState& s = plan.states[i];
    const std::string at = "states[" + std::to_string(i) + "]";
    for (const PlanContact& c : s.contacts)
      if (!isLimb(c.limb))
        throw InputError(path, at + ".effectors_in_contact",
                         "unknown limb '" + quoteCapped(c.limb, 100) + "' of robot " + problem.robot->name +
                             " (limbs: " + names + ")");
    for (const auto& [field, name] : {std::pair<const char*, const std::string*>{"broke", &s.broke}, {"made", &s.made}})
      if (!name->empty() && !isLimb(*name))
        throw InputError(path, at + "." + field,
                         "unknown limb '" + quoteCapped(*name, 100) + "' of robot " + problem.robot->name +
                             " (limbs: " + names + ")");
  }
  return plan;
}

MotionTable readMotionTable(const std::string& text, const std::string& name) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::exception& e) {
    throw InputError(name, "", std::string("malformed JSON: ") + e.what());
  }
  const Reader r(j, name, "");
  checkFormat(j, r);
  if (!r.has("motion"))
    r.fail("the plan has no motion (plan it with parameters.motion: true or acyclic plan --motion)");
  const Reader m = r["motion"];
  MotionTable t;
  t.dt = m["dt"].number();
  if (!(t.dt > 0)) m["dt"].fail("expected a time step > 0 s");
  const Reader names = m["configuration"];
  t.columns.push_back("time");
  for (std::size_t i = 0; i < names.arraySize(); ++i) t.columns.push_back(names.at(i).string());
  const Reader q = m["q"];
  if (q.arraySize() > static_cast<std::size_t>(limits::kMaxMotionSamples))
    q.fail("more than " + std::to_string(limits::kMaxMotionSamples) +
           " samples (resource policy, docs/reliability.md)");
  for (std::size_t k = 0; k < q.arraySize(); ++k) {
    std::vector<double> row = q.at(k).numbers(static_cast<int>(names.arraySize()));
    row.insert(row.begin(), t.dt * static_cast<double>(k));
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::string motionTableCsv(const MotionTable& table) {
  std::string out;
  for (std::size_t i = 0; i < table.columns.size(); ++i) out += (i ? "," : "") + table.columns[i];
  out += "\n";
  for (const auto& row : table.rows) {
    for (std::size_t i = 0; i < row.size(); ++i) out += (i ? "," : "") + Json(row[i]).dump();
    out += "\n";
  }
  return out;
}

}  // namespace acyclic
