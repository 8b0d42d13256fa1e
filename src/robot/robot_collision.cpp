#include "acyclic/robot/self_collision.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>

#include <algorithm>
#include <set>

#include "acyclic/core/error.hpp"
#include "acyclic/core/files.hpp"
#include "acyclic/core/parallel.hpp"
#include "core/xml_scan.hpp"

namespace acyclic {

namespace {

std::shared_ptr<fcl::CollisionGeometryd> makeBvh(const TriangleMesh& mesh) {
  auto bvh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  // Median splits (FCL's default is the mean): balanced trees, about 12 % off Solo12's cold
  // set-up, where mesh-against-mesh tests dominate; the same verdicts (the triangles decide).
  bvh->bv_splitter.reset(new fcl::detail::BVSplitter<fcl::OBBRSSd>(fcl::detail::SPLIT_METHOD_MEDIAN));
  std::vector<fcl::Vector3d> pts(mesh.vertices.begin(), mesh.vertices.end());
  std::vector<fcl::Triangle> tris;
  tris.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) tris.emplace_back(t[0], t[1], t[2]);
  bvh->beginModel(static_cast<int>(tris.size()), static_cast<int>(pts.size()));
  bvh->addSubModel(pts, tris);
  bvh->endModel();
  bvh->computeLocalAABB();
  return bvh;
}

// SRDF: only <disable_collisions link1=".." link2=".."/> is read, from a file checked to be
// well-formed XML with a <robot> root (core/xml_scan.hpp: a malformed SRDF is refused, not
// half-read); every disable_collisions element must name two links of the robot.
std::vector<std::pair<std::string, std::string>> readSrdf(const std::string& path, const RobotModel& model) {
  const std::vector<XmlElement> elements = scanXml(readFile(path), path);
  if (elements.front().name != "robot")
    throw InputError(
        path, "line " + std::to_string(elements.front().line),
        "not an SRDF file (the root element is <" + quoteCapped(elements.front().name, 60) + ">, expected <robot>)");
  std::vector<std::pair<std::string, std::string>> out;
  int k = 0;
  for (const XmlElement& e : elements) {
    if (e.name != "disable_collisions") continue;
    const std::string field = "disable_collisions[" + std::to_string(k++) + "] (line " + std::to_string(e.line) + ")";
    const std::string* l1 = e.attribute("link1");
    const std::string* l2 = e.attribute("link2");
    if (!l1 || !l2) throw InputError(path, field, "expected attributes link1 and link2");
    for (const std::string* name : {l1, l2})
      if (!model.hasFrame(*name))
        throw InputError(path, field, "unknown link '" + quoteCapped(*name, 100) + "' in robot '" + model.name() + "'");
    out.emplace_back(*l1, *l2);
  }
  return out;
}

// A collision element as a geometry: a primitive with its FCL shape and its mesh, a mesh
// with its path only (loaded by loadMeshes).
RobotGeometry elementGeometry(const RobotModel& model, const CollisionElement& e,
                              const CollisionModelOptions& options) {
  RobotGeometry g;
  const Frame& f = model.frame(e.frame);
  g.name = e.name;
  g.frame = e.frame;
  g.joint = f.joint;
  g.X_FG = e.X_FG;
  g.X_JG = f.X_JF * e.X_FG;
  g.shape = e.shape;
  g.size = e.size;
  switch (e.shape) {
    case GeometryShape::Box:
      g.geometry = std::make_shared<fcl::Boxd>(e.size);
      g.mesh = makeBoxMesh(e.size);
      break;
    case GeometryShape::Cylinder:
      g.geometry = std::make_shared<fcl::Cylinderd>(e.size.x(), e.size.y());
      g.mesh = makeCylinderMesh(e.size.x(), e.size.y(), options.cylinderSegments);
      break;
    case GeometryShape::Sphere:
      g.geometry = std::make_shared<fcl::Sphered>(e.size.x());
      g.mesh = makeSphereMesh(e.size.x(), options.sphereSegments);
      break;
    case GeometryShape::Mesh:
      g.meshPath = e.meshPath;
      break;  // loaded below, each file once
  }
  if (g.geometry) g.geometry->computeLocalAABB();
  return g;
}

// Mesh geometries: each (file, scale) loaded and its BVH built once, shared by the geometries
// that use it (HyQ's 17 collision meshes are 4 files), the files on two threads.
void loadMeshes(const RobotModel& model, std::vector<RobotGeometry>& geometries) {
  const auto& elements = model.collisionElements();
  std::vector<int> first(elements.size(), -1);  // per geometry: the geometry whose mesh it shares
  std::vector<int> unique;
  for (std::size_t i = 0; i < elements.size(); ++i) {
    if (elements[i].shape != GeometryShape::Mesh) continue;
    for (int u : unique)
      if (elements[static_cast<std::size_t>(u)].meshPath == elements[i].meshPath &&
          elements[static_cast<std::size_t>(u)].scale == elements[i].scale) {
        first[i] = u;
        break;
      }
    if (first[i] < 0) {
      first[i] = static_cast<int>(i);
      unique.push_back(static_cast<int>(i));
    }
  }
  parallelFor(static_cast<int>(unique.size()), 2, [&](int k) {
    const auto i = static_cast<std::size_t>(unique[static_cast<std::size_t>(k)]);
    const auto& e = elements[i];
    RobotGeometry& g = geometries[i];
    try {
      MeshLoadOptions lo;
      lo.scale = e.scale;
      g.mesh = loadMesh(e.meshPath, lo);
    } catch (const InputError& err) {
      throw InputError(model.urdfPath(), "link '" + model.frame(e.frame).name + "' collision mesh '" + e.meshUri + "'",
                       std::string("cannot load ") + err.what());
    }
    g.geometry = makeBvh(g.mesh);
    g.geometry->computeLocalAABB();
  });
  for (std::size_t i = 0; i < elements.size(); ++i)
    if (first[i] >= 0 && first[i] != static_cast<int>(i)) {
      const RobotGeometry& src = geometries[static_cast<std::size_t>(first[i])];
      geometries[i].mesh = src.mesh;
      geometries[i].geometry = src.geometry;
    }
}

// The self-collision pairs: geometries on distinct bodies that are not parent and child, and
// whose links the SRDF does not disable.
void findSelfCollisionPairs(const RobotModel& model, const std::vector<RobotGeometry>& geometries,
                            const std::vector<std::pair<std::string, std::string>>& disabledLinks,
                            std::vector<std::pair<int, int>>& pairs) {
  std::set<std::pair<std::string, std::string>> disabled;
  for (const auto& [a, b] : disabledLinks) {
    disabled.emplace(a, b);
    disabled.emplace(b, a);
  }
  const int n = static_cast<int>(geometries.size());
  for (int i = 0; i < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const int bi = geometries[i].joint, bj = geometries[j].joint;
      if (bi == bj) continue;
      if (model.joint(bi).parent == bj || model.joint(bj).parent == bi) continue;
      if (disabled.count({model.frame(geometries[i].frame).name, model.frame(geometries[j].frame).name})) continue;
      pairs.emplace_back(i, j);
    }
  }
}

}  // namespace

RobotCollisionModel RobotCollisionModel::build(const RobotModel& model, const CollisionModelOptions& options) {
  RobotCollisionModel cm;
  for (const auto& e : model.collisionElements()) cm.geometries_.push_back(elementGeometry(model, e, options));
  loadMeshes(model, cm.geometries_);
  if (!options.srdfPath.empty()) cm.disabled_ = readSrdf(options.srdfPath, model);
  findSelfCollisionPairs(model, cm.geometries_, cm.disabled_, cm.pairs_);
  return cm;
}

std::vector<int> RobotCollisionModel::geometriesOfJoints(const std::vector<int>& joints) const {
  std::vector<int> out;
  for (int i = 0; i < ngeometries(); ++i)
    if (std::find(joints.begin(), joints.end(), geometries_[i].joint) != joints.end()) out.push_back(i);
  return out;
}

std::vector<int> RobotCollisionModel::geometriesOfFrame(int frame) const {
  std::vector<int> out;
  for (int i = 0; i < ngeometries(); ++i)
    if (geometries_[i].frame == frame) out.push_back(i);
  return out;
}

std::size_t RobotCollisionModel::triangleCount() const {
  std::size_t n = 0;
  for (const auto& g : geometries_) n += g.mesh.triangles.size();
  return n;
}

RobotCollisionData::RobotCollisionData(const RobotCollisionModel& collisionModel) {
  objects.reserve(collisionModel.ngeometries());
  for (const auto& g : collisionModel.geometries()) objects.emplace_back(g.geometry);
  mask.assign(collisionModel.ngeometries(), 0);
  request.num_max_contacts = 1;
  request.enable_contact = false;
  // FCL's own GJK/EPA: the libccd solver heap-allocates its shape wrappers on every call.
  request.gjk_solver_type = fcl::GST_INDEP;
  result.clear();
}

void RobotCollisionData::update(const RobotModel& /*model*/, const RobotCollisionModel& collisionModel,
                                const RobotData& kinematics) {
  const auto& geoms = collisionModel.geometries();
  const std::size_t n = geoms.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Iso3 X_WG = kinematics.X_WJ[geoms[i].joint] * geoms[i].X_JG;
    objects[i].setTransform(X_WG);
    objects[i].computeAABB();
  }
}

void selfCollision(const RobotModel& /*model*/, const RobotCollisionModel& collisionModel,
                   RobotCollisionData& collisionData, const SelfCollisionRequest& request,
                   SelfCollisionResult& result) {
  result = SelfCollisionResult();
  const bool subset = request.geometries != nullptr;
  if (subset)
    for (int g : *request.geometries) collisionData.mask[g] = 1;
  const auto& pairs = collisionModel.selfCollisionPairs();
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    const auto [a, b] = pairs[i];
    if (subset && !collisionData.mask[a] && !collisionData.mask[b]) continue;
    ++result.pairsTested;
    const auto& oa = collisionData.objects[a];
    const auto& ob = collisionData.objects[b];
    if (!oa.getAABB().overlap(ob.getAABB())) continue;
    if (request.prefilter && request.prefilter->apart(i, oa, ob)) continue;
    collisionData.result.clear();
    fcl::collide(&oa, &ob, collisionData.request, collisionData.result);
    if (collisionData.result.isCollision()) {
      result.collision = true;
      result.first = a;
      result.second = b;
      break;
    }
  }
  if (subset)
    for (int g : *request.geometries) collisionData.mask[g] = 0;
}

}  // namespace acyclic
