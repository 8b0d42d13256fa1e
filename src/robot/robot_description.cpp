#include "acyclic/robot/robot_description.hpp"

#include <cmath>
#include <sstream>

#include "acyclic/core/error.hpp"
#include "acyclic/core/files.hpp"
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

std::string resolveExisting(const YamlReader& r, const std::string& file) {
  const std::string rel = r.asString();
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
               "heuristic", "rom"});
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
  limb.heuristic = r.getString("heuristic", "manipulability");
  if (limb.heuristic != "manipulability" && limb.heuristic != "efort" && limb.heuristic != "reference")
    r["heuristic"].fail("expected one of manipulability, efort, reference; got '" + limb.heuristic + "'");
  if (r.has("rom")) limb.romPath = resolveExisting(r["rom"], file);
  return limb;
}

VecX readPosture(const RobotModel& model, const YamlReader& r) {
  r.expectMap();
  r.checkKeys({"root", "joints"});
  VecX q = neutralConfiguration(model);
  for (int j = 1; j < model.njoints(); ++j) q[model.joint(j).idxQ] = 0.0;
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

RobotDescription parse(const YamlReader& y, const std::string& path) {
  y.expectMap();
  y.checkKeys({"name", "urdf", "srdf", "package_dirs", "floating_base", "extra_root_joints", "limbs", "trunk_volume",
               "reference_postures", "default_posture"});
  RobotDescription d;
  d.file = path;
  d.urdfPath = resolveExisting(y["urdf"], path);
  if (y.has("srdf")) d.srdfPath = resolveExisting(y["srdf"], path);
  if (y.has("package_dirs")) {
    for (const auto& p : y["package_dirs"].sequence()) d.packageDirs.push_back(resolveRelativeTo(path, p.asString()));
  }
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
  CollisionModelOptions co;
  co.srdfPath = d.srdfPath;
  d.collision = RobotCollisionModel::build(d.model, co);

  if (y.has("extra_root_joints")) {
    for (const auto& r : y["extra_root_joints"].sequence()) {
      const int id = jointOf(d.model, r);
      if (id == 0) r.fail("expected a moving joint, not the robot's root");
      d.extraRootJoints.push_back(id);
    }
  }

  const auto limbs = y["limbs"].sequence();
  if (limbs.empty()) y["limbs"].fail("expected at least one limb");
  for (const auto& r : limbs) {
    Limb l = readLimb(d.model, r, path);
    for (const auto& other : d.limbs)
      if (other.name == l.name) r["name"].fail("duplicate limb name '" + l.name + "'");
    d.limbs.push_back(std::move(l));
  }

  const YamlReader postures = y["reference_postures"];
  postures.expectMap();
  for (const auto& key : postures.keys()) d.postures.push_back({key, readPosture(d.model, postures[key])});
  if (d.postures.empty()) postures.fail("expected at least one posture");
  if (y.has("default_posture")) {
    const std::string name = y.getString("default_posture");
    d.defaultPosture = -1;
    for (std::size_t i = 0; i < d.postures.size(); ++i)
      if (d.postures[i].name == name) d.defaultPosture = static_cast<int>(i);
    if (d.defaultPosture < 0) y["default_posture"].fail("unknown posture '" + name + "'");
  }

  if (y.has("trunk_volume")) {
    const YamlReader tv = y["trunk_volume"];
    tv.expectMap();
    tv.checkKeys({"links", "boxes"});
    // W0 is expressed in the root frame: place the default posture with the root at identity.
    VecX q = d.postures[d.defaultPosture].q;
    setRootPlacement(d.model, q, Iso3::Identity());
    RobotData data(d.model);
    forwardKinematics(d.model, data, q);
    if (tv.has("links")) {
      for (const auto& r : tv["links"].sequence()) {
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
        tb.source = "link " + d.model.frame(f).name;
        d.trunkVolume.push_back(tb);
      }
    }
    if (tv.has("boxes")) {
      for (const auto& r : tv["boxes"].sequence()) {
        r.expectMap();
        r.checkKeys({"frame", "center", "size"});
        const int f = r.has("frame") ? frameOf(d.model, r["frame"]) : 0;
        const Vec3 size = r.getVec3("size");
        if (!(size.minCoeff() > 0)) r["size"].fail("expected three positive sizes");
        TrunkBox tb;
        tb.X_RB = data.X_WF[f] * makeIso(r.getVec3("center", Vec3::Zero()));
        tb.size = size;
        tb.source = "box " + d.model.frame(f).name;
        d.trunkVolume.push_back(tb);
      }
    }
  }
  return d;
}

}  // namespace

RobotDescription loadRobotDescription(const std::string& path) { return parse(YamlReader::fromFile(path), path); }

RobotDescription loadRobotDescriptionFromString(const std::string& text, const std::string& name) {
  return parse(YamlReader::fromString(text, name), name);
}

}  // namespace acyclic
