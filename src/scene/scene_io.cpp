#include "acyclic/scene/scene_io.hpp"

#include <cmath>
#include <filesystem>

#include "acyclic/core/error.hpp"
#include "acyclic/core/files.hpp"
#include "acyclic/core/limits.hpp"
#include "acyclic/core/mesh.hpp"
#include "acyclic/core/progress.hpp"
#include "scene/scene_yaml.hpp"

namespace acyclic {

namespace {
std::string resolve(const std::string& baseDir, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute()) return path;
  return (std::filesystem::path(baseDir.empty() ? "." : baseDir) / p).lexically_normal().string();
}

double positive(const YamlReader& node, const std::string& key) {
  const YamlReader v = node[key];
  const double x = v.asDouble();
  if (!(x > 0)) v.fail("expected a positive number, got " + v.asString());
  if (x > limits::kMaxCoordinate) v.fail("expected at most 1e4 m, got " + v.asString());
  return x;
}

Vec3 positiveVec3(const YamlReader& v) {
  const Vec3 x = v.asVec3();
  if (!(x.array() > 0).all() || x.maxCoeff() > limits::kMaxCoordinate)
    v.fail("expected three positive numbers up to 1e4, got [" + formatNumber(x.x()) + ", " + formatNumber(x.y()) +
           ", " + formatNumber(x.z()) + "]");
  return x;
}
}  // namespace

Obstacle readObstacle(const YamlReader& node, const std::string& baseDir) {
  node.checkKeys({"name", "box", "cylinder", "mesh", "scale", "pose", "friction", "contact"});
  const YamlReader nameNode = node["name"];
  const std::string name = nameNode.asString();
  if (name.empty()) nameNode.fail("expected a non-empty obstacle name");

  int shapes = 0;
  for (const char* k : {"box", "cylinder", "mesh"}) shapes += node.has(k) ? 1 : 0;
  if (shapes != 1)
    node.fail("expected exactly one of box, cylinder, mesh for obstacle '" + name + "', got " + std::to_string(shapes));
  if (node.has("scale") && !node.has("mesh")) node["scale"].fail("scale applies to mesh obstacles only");

  const Iso3 X_WO = node.has("pose") ? node["pose"].asPose() : Iso3::Identity();
  std::optional<Obstacle> o;
  if (node.has("box")) {
    const YamlReader box = node["box"];
    box.checkKeys({"size"});
    o.emplace(Obstacle::box(name, positiveVec3(box["size"]), X_WO));
  } else if (node.has("cylinder")) {
    const YamlReader cyl = node["cylinder"];
    cyl.checkKeys({"radius", "length"});
    const double radius = positive(cyl, "radius");
    const double length = positive(cyl, "length");
    o.emplace(Obstacle::cylinder(name, radius, length, X_WO));
  } else {
    const YamlReader meshNode = node["mesh"];
    // A path relative to the scene file, or package://NAME/... on the package search path
    // (docs/robot-description.md), e.g. the hpp-environments meshes.
    std::string path;
    if (isPackageUri(meshNode.asString())) {
      std::string searched;
      try {
        path = findPackageFile(meshNode.asString(), {}, &searched);
      } catch (const InputError& e) {
        meshNode.fail(e.message());
      }
      if (path.empty()) meshNode.fail("cannot resolve '" + meshNode.asString() + "' (searched in: " + searched + ")");
    } else {
      path = resolve(baseDir, meshNode.asString());
    }
    MeshLoadOptions options;
    if (node.has("scale")) options.scale = positiveVec3(node["scale"]);
    // Reading, then the BVH: a line on a terminal when a large mesh takes over a second.
    ProgressStage progress("scene " + name + " (read, BVH)", 2);
    TriangleMesh mesh;
    try {
      mesh = loadMesh(path, options);
    } catch (const InputError& e) {
      progress.finish(false);
      meshNode.fail(e.message() + " ('" + path + "')");
    }
    progress.update(1);
    o.emplace(name, std::move(mesh), X_WO, ObstacleKind::Mesh);
    progress.update(2);
    o->setSource(path, options.scale);
  }
  if (node.has("friction")) {
    const YamlReader f = node["friction"];
    const double mu = f.asDouble();
    if (mu < 0) f.fail("expected a friction coefficient >= 0, got " + f.asString());
    o->setFriction(mu);
  }
  o->setContact(node.getBool("contact", true));
  return std::move(*o);
}

void readObstacles(const YamlReader& list, const std::string& baseDir, Scene& scene) {
  for (const YamlReader& item : list.sequence()) {
    Obstacle o = readObstacle(item, baseDir);
    if (scene.contains(o.name())) {
      item["name"].fail("duplicate obstacle name '" + o.name() + "' (names must be unique in a scene)");
    }
    scene.add(std::move(o));
  }
}

Scene readScene(const YamlReader& root, const std::string& baseDir) {
  root.checkKeys({"obstacles"});
  Scene scene;
  readObstacles(root["obstacles"], baseDir, scene);
  return scene;
}

Scene loadScene(const std::string& path) {
  const YamlReader root = YamlReader::fromFile(path);
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return readScene(root, dir.empty() ? "." : dir);
}

Scene loadSceneFromString(const std::string& text, const std::string& name, const std::string& baseDir) {
  return readScene(YamlReader::fromString(text, name), baseDir);
}

}  // namespace acyclic
