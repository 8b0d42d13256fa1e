// `acyclic info FILE`: a summary of a robot description (joints, limbs, mass, COM, reference
// postures) or of a scene (obstacles, triangles, bounds). The kind of file is told by its
// top-level keys: `urdf` for a robot description, `obstacles` for a scene.
#include <algorithm>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "acyclic/core/error.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "acyclic/robot/robot_description.hpp"
#include "acyclic/scene/scene_io.hpp"
#include "commands.hpp"
#include "core/yaml_reader.hpp"

namespace acyclic::cli {
namespace {

std::string vec(const Vec3& v, int prec = 4) {
  char buf[128];
  std::snprintf(buf, sizeof(buf), "(%.*f, %.*f, %.*f)", prec, v.x(), prec, v.y(), prec, v.z());
  return buf;
}

std::string limit(double lo, double hi) {
  char buf[96];
  if (!std::isfinite(lo) && !std::isfinite(hi)) return "unbounded";
  std::snprintf(buf, sizeof(buf), "[%.4f, %.4f]", lo, hi);
  return buf;
}

nlohmann::json jvec(const Vec3& v) { return {v.x(), v.y(), v.z()}; }

int robotInfo(const std::string& file, bool asJson) {
  const RobotDescription d = loadRobotDescription(file);
  const RobotModel& m = d.model;
  RobotData data(m);
  forwardKinematics(m, data, d.defaultConfiguration());
  const Vec3 com = centerOfMass(m, data);
  const std::string& postureName = d.postures.at(d.defaultPosture).name;
  // Each effector's contact point and normal (world) at the default posture, and the root
  // height that puts the lowest contact point on z = 0 (a start placement on flat ground).
  std::vector<Vec3> contactPoints, contactNormals, downInEffector;
  double lowest = std::numeric_limits<double>::infinity();
  for (const Limb& l : d.limbs) {
    const Iso3& X = data.X_WF[static_cast<std::size_t>(l.effectorFrame)];
    contactPoints.push_back(X * l.effectorOffset);
    contactNormals.push_back(X.linear() * l.contactNormal);
    downInEffector.push_back(X.linear().transpose() * -Vec3::UnitZ());  // to write effector_offset / contact_normal
    lowest = std::min(lowest, contactPoints.back().z());
  }
  const double rootZ = m.hasFloatingBase() ? rootPlacement(m, d.defaultConfiguration()).translation().z() : 0.0;
  const double groundRootZ = rootZ - lowest;

  if (asJson) {
    nlohmann::json j;
    j["kind"] = "robot";
    j["name"] = d.name;
    j["file"] = d.file;
    j["urdf"] = d.urdfPath;
    j["floating_base"] = m.hasFloatingBase();
    j["nq"] = m.nq();
    j["nv"] = m.nv();
    j["mass"] = m.totalMass();
    j["com"] = jvec(com);
    j["default_posture"] = postureName;
    for (int i = 1; i < m.njoints(); ++i) {
      const Joint& jt = m.joint(i);
      j["joints"].push_back(
          {{"name", jt.name}, {"type", jointTypeName(jt.type)}, {"lower", jt.lower}, {"upper", jt.upper}});
    }
    for (const Limb& l : d.limbs) {
      nlohmann::json lj{{"name", l.name},
                        {"root_joint", m.joint(l.rootJoint).name},
                        {"effector_frame", m.frame(l.effectorFrame).name},
                        {"joints", l.joints.size()},
                        {"contact_type", contactTypeName(l.contactType)},
                        {"heuristic", l.heuristic}};
      const std::size_t k = j["limbs"].size();
      lj["contact_point"] = jvec(contactPoints[k]);
      lj["contact_normal_world"] = jvec(contactNormals[k]);
      lj["effector_body"] = m.joint(l.effectorBody).name;
      lj["world_down_in_effector_frame"] = jvec(downInEffector[k]);
      j["limbs"].push_back(lj);
    }
    for (int jid : d.extraRootJoints) j["extra_root_joints"].push_back(m.joint(jid).name);
    for (const auto& p : d.postures) j["postures"].push_back(p.name);
    j["collision_geometries"] = d.collision.ngeometries();
    j["self_collision_pairs"] = d.collision.selfCollisionPairs().size();
    j["trunk_boxes"] = d.trunkVolume.size();
    if (m.hasFloatingBase()) j["root_height_contacts_on_ground"] = groundRootZ;
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }

  std::printf("robot %s  (%s)\n", d.name.c_str(), d.file.c_str());
  std::printf("  urdf            %s%s%s\n", d.urdfPath.c_str(), d.srdfPath.empty() ? "" : "\n  srdf            ",
              d.srdfPath.c_str());
  std::printf("  base            %s, nq %d, nv %d, %d moving joints, %d frames\n",
              m.hasFloatingBase() ? "floating" : "fixed", m.nq(), m.nv(), m.njoints() - 1, m.nframes());
  std::printf("  mass            %.3f kg\n", m.totalMass());
  std::printf("  COM             %s m in %s\n", vec(com).c_str(), postureName.c_str());
  std::printf("  collision       %d geometries, %zu self-collision pairs checked\n", d.collision.ngeometries(),
              d.collision.selfCollisionPairs().size());
  std::printf("  trunk volume W0 %zu boxes (before scaling by s)\n", d.trunkVolume.size());
  std::string extra;
  for (int jid : d.extraRootJoints) extra += (extra.empty() ? "" : ", ") + m.joint(jid).name;
  std::printf("  extra root      %s\n", extra.empty() ? "none" : extra.c_str());
  std::printf("  limbs (%zu)\n", d.limbs.size());
  for (const Limb& l : d.limbs) {
    std::printf("    %-8s %s -> %s, %zu joints, %s contact", l.name.c_str(), m.joint(l.rootJoint).name.c_str(),
                m.frame(l.effectorFrame).name.c_str(), l.joints.size(), contactTypeName(l.contactType));
    if (l.contactType == ContactType::Surface) std::printf(" %.3f x %.3f m", l.soleSize.x(), l.soleSize.y());
    std::printf(", offset %s, normal %s, heuristic %s\n", vec(l.effectorOffset, 3).c_str(),
                vec(l.contactNormal, 3).c_str(), l.heuristic.c_str());
    const std::size_t k = static_cast<std::size_t>(&l - d.limbs.data());
    std::printf("             contact point %s m, normal %s in %s; world down in the effector frame %s\n",
                vec(contactPoints[k], 3).c_str(), vec(contactNormals[k], 3).c_str(), postureName.c_str(),
                vec(downInEffector[k], 3).c_str());
  }
  if (m.hasFloatingBase() && !d.limbs.empty())
    std::printf("  root height     %.4f m puts the lowest contact point of %s on z = 0\n", groundRootZ,
                postureName.c_str());
  std::printf("  reference postures:");
  for (std::size_t i = 0; i < d.postures.size(); ++i)
    std::printf(" %s%s", d.postures[i].name.c_str(), static_cast<int>(i) == d.defaultPosture ? " (default)" : "");
  std::printf("\n  joints (%d)\n", m.njoints() - 1);
  for (int i = 1; i < m.njoints(); ++i) {
    const Joint& jt = m.joint(i);
    std::printf("    %-16s %-10s %s\n", jt.name.c_str(), jointTypeName(jt.type), limit(jt.lower, jt.upper).c_str());
  }
  return 0;
}

int sceneInfo(const std::string& file, bool asJson) {
  const Scene scene = loadScene(file);
  const auto b = scene.bounds();
  if (asJson) {
    nlohmann::json j;
    j["kind"] = "scene";
    j["file"] = file;
    j["triangles"] = scene.triangleCount();
    if (!scene.empty()) j["bounds"] = {jvec(b.min()), jvec(b.max())};
    for (std::size_t i = 0; i < scene.size(); ++i) {
      const Obstacle& o = scene.obstacle(i);
      j["obstacles"].push_back({{"name", o.name()},
                                {"triangles", o.triangleCount()},
                                {"contact", o.contact()},
                                {"bounds", {jvec(o.bounds().min()), jvec(o.bounds().max())}}});
    }
    std::printf("%s\n", j.dump(2).c_str());
    return 0;
  }
  std::printf("scene  (%s)\n", file.c_str());
  std::printf("  obstacles  %zu, %zu triangles\n", scene.size(), scene.triangleCount());
  if (!scene.empty()) std::printf("  bounds     %s .. %s m\n", vec(b.min(), 3).c_str(), vec(b.max(), 3).c_str());
  for (std::size_t i = 0; i < scene.size(); ++i) {
    const Obstacle& o = scene.obstacle(i);
    std::printf("    %-16s %6zu triangles  %s .. %s%s\n", o.name().c_str(), o.triangleCount(),
                vec(o.bounds().min(), 3).c_str(), vec(o.bounds().max(), 3).c_str(),
                o.contact() ? "" : "  (not a contact surface)");
  }
  return 0;
}

}  // namespace

void registerInfo(CLI::App& app, Runner& run) {
  auto* sub = app.add_subcommand("info", "Print a summary of a robot description or a scene file (YAML)");
  static std::string file;
  static bool asJson = false;
  sub->add_option("FILE", file, "robot description (e.g. data/robots/hrp2/hrp2.yaml) or scene (data/scenes/*.yaml)")
      ->required();
  sub->add_flag("--json", asJson, "Print the summary as JSON");
  sub->callback([&run]() {
    run = []() {
      const YamlReader top = YamlReader::fromFile(file);
      if (!top.isMap()) top.fail("expected a robot description (with 'urdf') or a scene (with 'obstacles')");
      if (top.has("urdf")) return robotInfo(file, asJson);
      if (top.has("obstacles")) return sceneInfo(file, asJson);
      throw InputError(file, "", "not a robot description (no 'urdf' key) nor a scene (no 'obstacles' key)");
    };
  });
}

}  // namespace acyclic::cli
