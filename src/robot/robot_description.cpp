#include "acyclic/robot/robot_description.hpp"

#include <algorithm>
#include <cmath>
#include <regex>
#include <sstream>

#include "acyclic/core/error.hpp"
#include "acyclic/core/files.hpp"
#include "acyclic/core/log.hpp"
#include "acyclic/core/se3.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "core/yaml_reader.hpp"

namespace acyclic {

const Limb& RobotDescription::limb(const std::string& limbName) const { return limbs[limbIndex(limbName)]; }

int RobotDescription::limbIndex(const std::string& limbName) const {
  for (std::size_t i = 0; i < limbs.size(); ++i)
    if (limbs[i].name == limbName) return static_cast<int>(i);
  std::string names;
  for (const auto& l : limbs) names += (names.empty() ? "" : ", ") + l.name;
  throw InputError(file, "limbs", "unknown limb '" + limbName + "' (limbs: " + names + ")");
}

const ReferencePosture& RobotDescription::posture(const std::string& postureName) const {
  for (const auto& p : postures)
    if (p.name == postureName) return p;
  std::string names;
  for (const auto& p : postures) names += (names.empty() ? "" : ", ") + p.name;
  throw InputError(file, "reference_postures", "unknown posture '" + postureName + "' (postures: " + names + ")");
}

namespace {

// A path relative to the file, or a package:// URI on the package search path.
std::string resolveExisting(const YamlReader& r, const std::string& file,
                            const std::vector<std::string>& packageDirs = {}) {
  const std::string rel = r.asString();
  if (isPackageUri(rel)) {
    std::string searched, found;
    try {
      found = findPackageFile(rel, packageDirs, &searched);
    } catch (const InputError& e) {
      r.fail(e.message());
    }
    if (found.empty()) r.fail("cannot resolve '" + rel + "' (searched in: " + searched + ")");
    return found;
  }
  const std::string p = resolveRelativeTo(file, rel);
  if (const std::string why = whyNotReadable(p); !why.empty())
    r.fail(why == "not found" ? "file not found: " + p : p + ": " + why);
  return p;
}

int jointOf(const RobotModel& model, const YamlReader& r) {
  const std::string name = r.asString();
  try {
    return model.jointId(name);
  } catch (const InputError& e) {
    r.fail(e.message());
  }
}

int frameOf(const RobotModel& model, const YamlReader& r) {
  const std::string name = r.asString();
  try {
    return model.frameId(name);
  } catch (const InputError& e) {
    r.fail(e.message());
  }
}

Limb readLimb(const RobotModel& model, const YamlReader& r, const std::string& file) {
  r.expectMap();
  r.checkKeys({"name", "root_joint", "effector_frame", "effector_offset", "contact_normal", "contact_type", "sole_size",
               "heuristic", "rom", "contact_zone", "contact_links"});
  const std::string name = r.getString("name");
  const int root = jointOf(model, r["root_joint"]);
  if (root == 0) r["root_joint"].fail("the root joint of a limb must be a moving joint, not the robot's root");
  const int eff = frameOf(model, r["effector_frame"]);
  Limb limb;
  try {
    limb = makeLimb(model, name, model.joint(root).name, model.frame(eff).name);
  } catch (const InputError& e) {
    r["effector_frame"].fail(e.message());
  }
  limb.effectorOffset = r.getVec3("effector_offset", Vec3::Zero());
  if (r.has("contact_normal")) {
    const Vec3 n = r.getVec3("contact_normal");
    if (!(n.norm() > 1e-9)) r["contact_normal"].fail("expected a non-zero vector");
    limb.contactNormal = n.normalized();
  }
  const std::string type = r.getString("contact_type", "point");
  if (type == "point") {
    limb.contactType = ContactType::Point;
    if (r.has("sole_size")) r["sole_size"].fail("sole_size is only for contact_type: surface");
  } else if (type == "surface") {
    limb.contactType = ContactType::Surface;
    const auto s = r["sole_size"].asDoubles(2);
    if (!(s[0] > 0 && s[1] > 0)) r["sole_size"].fail("expected two positive sizes [x, y]");
    limb.soleSize = Eigen::Vector2d(s[0], s[1]);
  } else {
    r["contact_type"].fail("expected 'point' or 'surface', got '" + type + "'");
  }
  // A name of the contact layer's heuristics (contact/heuristic.hpp), which checks it when a
  // problem uses the robot (loadProblem, validate).
  limb.heuristic = r.getString("heuristic", "manipulability");
  if (r.has("rom")) limb.romPath = resolveExisting(r["rom"], file);
  if (r.has("contact_zone")) {
    const YamlReader z = r["contact_zone"];
    z.expectMap();
    z.checkKeys({"radius", "margin"});
    limb.contactRadius = z.getDouble("radius", limb.contactRadius);
    limb.zoneMargin = z.getDouble("margin", limb.zoneMargin);
    if (!(limb.contactRadius >= 0 && limb.contactRadius <= 1)) z["radius"].fail("expected a radius in [0, 1] m");
    if (!(limb.zoneMargin >= 0 && limb.zoneMargin <= 0.5)) z["margin"].fail("expected a margin in [0, 0.5] m");
  }
  if (r.has("contact_links")) {
    for (const auto& l : r["contact_links"].sequence()) limb.contactFrames.push_back(frameOf(model, l));
  }
  return limb;
}

// The joint values of the SRDF's <group_state name="NAME">: joint name -> its values (the
// root joint has 7: x y z qx qy qz qw, Pinocchio's convention).
std::vector<std::pair<std::string, std::vector<double>>> readGroupState(const std::string& srdf,
                                                                        const std::string& name,
                                                                        const YamlReader& where) {
  if (srdf.empty()) where.fail("a posture from the SRDF needs the description's 'srdf'");
  std::string text = readFile(srdf);
  for (std::size_t a = text.find("<!--"); a != std::string::npos; a = text.find("<!--", a)) {
    const std::size_t b = text.find("-->", a);
    if (b == std::string::npos) throw InputError(srdf, "", "malformed XML: unterminated comment");
    text.erase(a, b + 3 - a);
  }
  static const std::regex state(R"(<group_state\b([^>]*)>([\s\S]*?)</group_state\s*>)");
  static const std::regex nameAttr(R"(\bname\s*=\s*["']([^"']*)["'])");
  static const std::regex valueAttr(R"(\bvalue\s*=\s*["']([^"']*)["'])");
  static const std::regex joint(R"(<joint\b([^>]*)/?>)");
  std::vector<std::string> names;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), state); it != std::sregex_iterator(); ++it) {
    const std::string attrs = (*it)[1];
    std::smatch m;
    if (!std::regex_search(attrs, m, nameAttr)) continue;
    names.push_back(m[1]);
    if (m[1] != name) continue;
    std::vector<std::pair<std::string, std::vector<double>>> out;
    const std::string body = (*it)[2];
    for (auto jt = std::sregex_iterator(body.begin(), body.end(), joint); jt != std::sregex_iterator(); ++jt) {
      const std::string ja = (*jt)[1];
      std::smatch jn, jv;
      if (!std::regex_search(ja, jn, nameAttr) || !std::regex_search(ja, jv, valueAttr))
        throw InputError(srdf, "group_state " + name, "a <joint> without name or value");
      std::istringstream values(jv[1].str());
      std::vector<double> v;
      for (double x; values >> x;) v.push_back(x);
      if (!values.eof() || v.empty() || !std::all_of(v.begin(), v.end(), [](double x) { return std::isfinite(x); }))
        throw InputError(srdf, "group_state " + name + ", joint " + jn[1].str(),
                         "expected finite numbers, got '" + jv[1].str() + "'");
      out.emplace_back(jn[1], std::move(v));
    }
    return out;
  }
  std::string known;
  for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
  where.fail("no group_state '" + name + "' in " + srdf + " (it has: " + (known.empty() ? "none" : known) + ")");
}

VecX readPosture(const RobotModel& model, const YamlReader& r, const std::string& srdf) {
  r.expectMap();
  r.checkKeys({"srdf", "root", "joints"});
  VecX q = neutralConfiguration(model);
  for (int j = 1; j < model.njoints(); ++j) q[model.joint(j).idxQ] = 0.0;
  if (r.has("srdf")) {
    // Joints the SRDF names that the model does not have are errors; the root joint is the
    // SRDF's virtual floating joint (any name with 7 values).
    for (const auto& [name, v] : readGroupState(srdf, r.getString("srdf"), r["srdf"])) {
      if (v.size() == 7) {
        if (!model.hasFloatingBase())
          r["srdf"].fail("group_state joint '" + name + "' places a root, the robot has a fixed base");
        Quat quat(v[6], v[3], v[4], v[5]);
        if (std::abs(quat.norm() - 1) > 1e-3)
          r["srdf"].fail("group_state joint '" + name + "': quaternion is not unit");
        Iso3 X = Iso3::Identity();
        X.linear() = quat.normalized().toRotationMatrix();
        X.translation() = Vec3(v[0], v[1], v[2]);
        setRootPlacement(model, q, X);
        continue;
      }
      int id = -1;
      try {
        id = model.jointId(name);
      } catch (const InputError& e) {
        r["srdf"].fail("group_state joint: " + e.message());
      }
      const Joint& J = model.joint(id);
      if (v.size() != 1 || J.nq != 1) r["srdf"].fail("group_state joint '" + name + "': expected one value");
      if (!(v[0] >= J.lower - 1e-9 && v[0] <= J.upper + 1e-9)) {
        std::ostringstream ss;
        ss << "group_state value " << v[0] << " outside the limits [" << J.lower << ", " << J.upper << "] of joint '"
           << name << "'";
        r["srdf"].fail(ss.str());
      }
      q[J.idxQ] = v[0];
    }
  }
  if (r.has("root")) {
    if (!model.hasFloatingBase())
      r["root"].fail("the robot has a fixed base (floating_base: false): no root placement");
    setRootPlacement(model, q, r["root"].asPose());
  }
  if (r.has("joints")) {
    const YamlReader joints = r["joints"];
    joints.expectMap();
    for (const auto& key : joints.keys()) {
      const YamlReader v = joints[key];
      int id = -1;
      try {
        id = model.jointId(key);
      } catch (const InputError& e) {
        v.fail(e.message());
      }
      if (id == 0) v.fail("the root is set with 'root', not in 'joints'");
      const Joint& J = model.joint(id);
      const double x = v.asDouble();
      if (!(x >= J.lower - 1e-9 && x <= J.upper + 1e-9)) {
        std::ostringstream ss;
        ss << "value " << x << " outside the limits [" << J.lower << ", " << J.upper << "] of joint '" << key << "'";
        v.fail(ss.str());
      }
      q[J.idxQ] = x;
    }
  }
  return q;
}

}  // namespace

namespace {

// `package_dirs`, `urdf`, `srdf`, `floating_base`: the kinematic model, with a positive mass;
// `name` (default the URDF's).
void readModel(const YamlReader& y, const std::string& path, RobotDescription& d) {
  if (y.has("package_dirs")) {
    for (const auto& p : y["package_dirs"].sequence()) d.packageDirs.push_back(resolveRelativeTo(path, p.asString()));
  }
  d.urdfPath = resolveExisting(y["urdf"], path, d.packageDirs);
  if (y.has("srdf")) d.srdfPath = resolveExisting(y["srdf"], path, d.packageDirs);
  UrdfOptions uo;
  uo.packageDirs = d.packageDirs;
  uo.floatingBase = y.getBool("floating_base", true);
  d.model = RobotModel::fromUrdf(d.urdfPath, uo);
  // A robot to plan for stands in static equilibrium: it needs a positive total mass (the
  // LP's gravity term); a URDF without <inertial> masses is reported here, at load.
  if (!(d.model.totalMass() > 0) || !std::isfinite(d.model.totalMass()))
    y["urdf"].fail("the robot's total mass is " + formatNumber(d.model.totalMass()) + " kg (URDF " + d.urdfPath +
                   "): expected > 0, from the links' <inertial><mass>");
  d.name = y.getString("name", d.model.name());
}

// `joint_limits`: {JOINT: [lo, hi]} over the URDF's; a warning for a joint whose limits span
// more than a turn.
void readJointLimits(const YamlReader& y, const std::string& path, RobotDescription& d) {
  if (y.has("joint_limits")) {
    const YamlReader jl = y["joint_limits"];
    jl.expectMap();
    for (const auto& key : jl.keys()) {
      const YamlReader v = jl[key];
      const auto lim = v.asDoubles(2);
      int id = -1;
      try {
        id = d.model.jointId(key);
        d.model.setJointLimits(id, lim[0], lim[1]);
      } catch (const InputError& e) {
        v.fail(e.message());
      }
    }
  }
  for (int j = 1; j < d.model.njoints(); ++j) {
    const Joint& J = d.model.joint(j);
    if (J.nq == 1 && std::isfinite(J.lower) && std::isfinite(J.upper) &&
        J.upper - J.lower > 2 * 3.14159265358979323846 + 1e-6)
      ACYCLIC_WARN(path << ": joint '" << J.name << "' has limits spanning " << (J.upper - J.lower)
                        << " rad (more than a turn); narrow them with joint_limits: {" << J.name << ": [lo, hi]}");
  }
}

// `extra_root_joints`: [JOINT...], moving joints.
void readExtraRootJoints(const YamlReader& y, RobotDescription& d) {
  if (y.has("extra_root_joints")) {
    for (const auto& r : y["extra_root_joints"].sequence()) {
      const int id = jointOf(d.model, r);
      if (id == 0) r.fail("expected a moving joint, not the robot's root");
      d.extraRootJoints.push_back(id);
    }
  }
}

// `limbs`: at least one, with distinct names.
void readLimbs(const YamlReader& y, const std::string& path, RobotDescription& d) {
  const auto limbs = y["limbs"].sequence();
  if (limbs.empty()) y["limbs"].fail("expected at least one limb");
  for (const auto& r : limbs) {
    Limb l = readLimb(d.model, r, path);
    for (const auto& other : d.limbs)
      if (other.name == l.name) r["name"].fail("duplicate limb name '" + l.name + "'");
    d.limbs.push_back(std::move(l));
  }
}

// `reference_postures`: {NAME: POSTURE}, at least one; `default_posture`: one of them.
void readPostures(const YamlReader& y, RobotDescription& d) {
  const YamlReader postures = y["reference_postures"];
  postures.expectMap();
  for (const auto& key : postures.keys()) d.postures.push_back({key, readPosture(d.model, postures[key], d.srdfPath)});
  if (d.postures.empty()) postures.fail("expected at least one posture");
  if (y.has("default_posture")) {
    const std::string name = y.getString("default_posture");
    d.defaultPosture = -1;
    for (std::size_t i = 0; i < d.postures.size(); ++i)
      if (d.postures[i].name == name) d.defaultPosture = static_cast<int>(i);
    if (d.defaultPosture < 0) y["default_posture"].fail("unknown posture '" + name + "'");
  }
}

// trunk_volume `links`: the bounding box of each link's collision geometry (in the posture of
// `data`).
void readTrunkLinks(const YamlReader& links, const RobotData& data, RobotDescription& d) {
  for (const auto& r : links.sequence()) {
    const int f = frameOf(d.model, r);
    const auto ids = d.collision.geometriesOfFrame(f);
    if (ids.empty()) r.fail("link '" + d.model.frame(f).name + "' has no collision geometry");
    Eigen::AlignedBox3d box;
    for (int g : ids) {
      const auto& geom = d.collision.geometry(g);
      const Iso3 X = data.X_WJ[geom.joint] * geom.X_JG;
      for (const auto& v : geom.mesh.vertices) box.extend(X * v);
    }
    TrunkBox tb;
    tb.X_RB = makeIso(box.center());
    tb.size = box.sizes();
    tb.joint = d.model.frame(f).joint;
    tb.source = "link " + d.model.frame(f).name;
    d.trunkVolume.push_back(tb);
  }
}

// trunk_volume `boxes`: [{frame, center, size}...].
void readTrunkBoxes(const YamlReader& boxes, const RobotData& data, RobotDescription& d) {
  for (const auto& r : boxes.sequence()) {
    r.expectMap();
    r.checkKeys({"frame", "center", "size"});
    const int f = r.has("frame") ? frameOf(d.model, r["frame"]) : 0;
    const Vec3 size = r.getVec3("size");
    if (!(size.minCoeff() > 0)) r["size"].fail("expected three positive sizes");
    TrunkBox tb;
    tb.X_RB = data.X_WF[f] * makeIso(r.getVec3("center", Vec3::Zero()));
    tb.size = size;
    tb.joint = d.model.frame(f).joint;
    tb.source = "box " + d.model.frame(f).name;
    d.trunkVolume.push_back(tb);
  }
}

// `trunk_volume`: {links, boxes}.
void readTrunkVolume(const YamlReader& y, RobotDescription& d) {
  if (y.has("trunk_volume")) {
    const YamlReader tv = y["trunk_volume"];
    tv.expectMap();
    tv.checkKeys({"links", "boxes"});
    // W0 is expressed in the root frame: place the default posture with the root at identity.
    VecX q = d.postures[d.defaultPosture].q;
    setRootPlacement(d.model, q, Iso3::Identity());
    RobotData data(d.model);
    forwardKinematics(d.model, data, q);
    if (tv.has("links")) readTrunkLinks(tv["links"], data, d);
    if (tv.has("boxes")) readTrunkBoxes(tv["boxes"], data, d);
  }
}

RobotDescription parse(const YamlReader& y, const std::string& path) {
  y.expectMap();
  y.checkKeys({"name", "urdf", "srdf", "package_dirs", "floating_base", "extra_root_joints", "joint_limits", "limbs",
               "trunk_volume", "reference_postures", "default_posture"});
  RobotDescription d;
  d.file = path;
  readModel(y, path, d);
  readJointLimits(y, path, d);
  CollisionModelOptions co;
  co.srdfPath = d.srdfPath;
  d.collision = RobotCollisionModel::build(d.model, co);
  readExtraRootJoints(y, d);
  readLimbs(y, path, d);
  readPostures(y, d);
  readTrunkVolume(y, d);
  return d;
}

}  // namespace

RobotDescription loadRobotDescription(const std::string& path) { return parse(YamlReader::fromFile(path), path); }

RobotDescription loadRobotDescriptionFromString(const std::string& text, const std::string& name) {
  return parse(YamlReader::fromString(text, name), name);
}

}  // namespace acyclic
