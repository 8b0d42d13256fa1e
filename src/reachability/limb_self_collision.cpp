#include "acyclic/reachability/limb_self_collision.hpp"

#include <fcl/geometry/shape/convex.h>
#include <fcl/narrowphase/collision.h>

#include <algorithm>
#include <mutex>

#include "acyclic/core/error.hpp"
#include "acyclic/reachability/convex_hull.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "convex_gjk.hpp"

namespace acyclic {

namespace {
using Hull = SamplingHullCache::Entry;

Hull hullOf(const RobotGeometry& g) {
  ConvexPolytope hull;
  try {
    hull = convexHull(g.mesh.vertices);
  } catch (const Error&) {
    return {};  // flat or degenerate mesh: no hull, the mesh is tested directly
  }
  auto vertices = std::make_shared<std::vector<fcl::Vector3d>>(hull.mesh.vertices.begin(), hull.mesh.vertices.end());
  auto faces = std::make_shared<std::vector<int>>();
  faces->reserve(4 * hull.mesh.triangles.size());
  for (const auto& t : hull.mesh.triangles) faces->insert(faces->end(), {3, t[0], t[1], t[2]});
  auto convex = std::make_shared<fcl::Convexd>(vertices, static_cast<int>(hull.mesh.triangles.size()), faces, false);
  convex->computeLocalAABB();
  return {convex, std::make_shared<const ConvexSupport>(ConvexSupport::polytope(hull))};
}

// The support of a primitive (the shapes of RobotCollisionModel: full box size, cylinder
// (radius, length) along z, sphere radius).
std::shared_ptr<const ConvexSupport> primitiveSupport(const RobotGeometry& g) {
  switch (g.shape) {
    case GeometryShape::Box:
      return std::make_shared<const ConvexSupport>(ConvexSupport::box(0.5 * g.size));
    case GeometryShape::Cylinder:
      return std::make_shared<const ConvexSupport>(ConvexSupport::cylinder(g.size.x(), 0.5 * g.size.y()));
    case GeometryShape::Sphere:
      return std::make_shared<const ConvexSupport>(ConvexSupport::sphere(g.size.x()));
    case GeometryShape::Mesh:
      break;
  }
  return nullptr;
}
Hull entryOf(const RobotGeometry& g) {
  if (g.shape == GeometryShape::Mesh) return hullOf(g);
  return {nullptr, primitiveSupport(g)};
}
}  // namespace

struct SamplingHullCache::Slot {
  std::once_flag once;
  Entry entry;
};

SamplingHullCache::SamplingHullCache(const RobotDescription& d)
    : description_(&d), slots_(new Slot[static_cast<std::size_t>(d.collision.ngeometries())]) {}

SamplingHullCache::~SamplingHullCache() = default;

const SamplingHullCache::Entry& SamplingHullCache::get(int geometry) const {
  Slot& slot = slots_[static_cast<std::size_t>(geometry)];
  std::call_once(slot.once, [&] { slot.entry = entryOf(description_->collision.geometry(geometry)); });
  return slot.entry;
}

LimbSelfCollisionModel::LimbSelfCollisionModel(const RobotDescription& d, int limbIndex, const VecX& reference,
                                               MeshTest meshTest, const SamplingHullCache* hulls)
    : description_(&d), meshTest_(meshTest) {
  if (hulls != nullptr && &hulls->description() != &d)
    throw Error("LimbSelfCollisionModel: the hull cache belongs to another robot description");
  const RobotModel& model = d.model;
  const RobotCollisionModel& cm = d.collision;
  const Limb& limb = d.limbs.at(static_cast<std::size_t>(limbIndex));
  std::vector<char> moving(static_cast<std::size_t>(cm.ngeometries()), 0);
  for (int g : cm.geometriesOfJoints(model.subtree(limb.rootJoint))) moving[static_cast<std::size_t>(g)] = 1;
  std::vector<char> used(moving.size(), 0);
  std::vector<std::pair<int, int>> modelPairs;
  for (const auto& [a, b] : cm.selfCollisionPairs()) {
    if (!moving[static_cast<std::size_t>(a)] && !moving[static_cast<std::size_t>(b)]) continue;
    modelPairs.emplace_back(a, b);
    used[static_cast<std::size_t>(a)] = used[static_cast<std::size_t>(b)] = 1;
  }
  RobotData data(model);
  forwardKinematics(model, data, reference);
  std::vector<int> index(moving.size(), -1);
  for (int pass = 1; pass >= 0; --pass)  // moving geometries first
    for (int i = 0; i < cm.ngeometries(); ++i) {
      if (!used[static_cast<std::size_t>(i)] || moving[static_cast<std::size_t>(i)] != pass) continue;
      const RobotGeometry& rg = cm.geometry(i);
      Geometry g;
      g.id = i;
      g.moving = pass == 1;
      const Hull h = hulls != nullptr ? hulls->get(i) : entryOf(rg);
      g.hull = h.hull;
      g.support = h.support;
      g.mesh = g.hull != nullptr;
      if (!g.hull) g.hull = rg.geometry;
      g.X_WG = data.X_WJ[static_cast<std::size_t>(rg.joint)] * rg.X_JG;
      index[static_cast<std::size_t>(i)] = static_cast<int>(geometries_.size());
      geometries_.push_back(std::move(g));
      moving_ += pass;
    }
  for (auto [a, b] : modelPairs) {
    int ia = index[static_cast<std::size_t>(a)], ib = index[static_cast<std::size_t>(b)];
    if (!geometries_[static_cast<std::size_t>(ia)].moving) std::swap(ia, ib);
    pairs_.emplace_back(ia, ib);
  }
}

LimbSelfCollisionData::LimbSelfCollisionData(const LimbSelfCollisionModel& m) {
  const RobotCollisionModel& cm = m.description().collision;
  hulls.reserve(m.geometries().size());
  meshes.reserve(m.geometries().size());
  hints.assign(2 * m.pairs().size(), 0);
  for (const auto& g : m.geometries()) {
    hulls.emplace_back(g.hull);
    meshes.emplace_back(cm.geometry(g.id).geometry);
    hulls.back().setTransform(g.X_WG);
    hulls.back().computeAABB();
    meshes.back().setTransform(g.X_WG);
  }
  request.num_max_contacts = 1;
  request.enable_contact = false;
  // FCL's own GJK/EPA: the libccd solver heap-allocates its shape wrappers on every call.
  request.gjk_solver_type = fcl::GST_INDEP;
}

bool LimbSelfCollisionData::collides(const LimbSelfCollisionModel& m, const RobotData& kinematics) {
  const RobotCollisionModel& cm = m.description().collision;
  const auto& geometries = m.geometries();
  for (int i = 0; i < m.moving_; ++i) {
    const RobotGeometry& rg = cm.geometry(geometries[static_cast<std::size_t>(i)].id);
    const Iso3 X_WG = kinematics.X_WJ[static_cast<std::size_t>(rg.joint)] * rg.X_JG;
    hulls[static_cast<std::size_t>(i)].setTransform(X_WG);
    hulls[static_cast<std::size_t>(i)].computeAABB();
    meshes[static_cast<std::size_t>(i)].setTransform(X_WG);
  }
  for (std::size_t pair = 0; pair < m.pairs().size(); ++pair) {
    const auto [a, b] = m.pairs()[pair];
    const auto ua = static_cast<std::size_t>(a), ub = static_cast<std::size_t>(b);
    if (!hulls[ua].getAABB().overlap(hulls[ub].getAABB())) continue;
    const ConvexSupport *sa = geometries[ua].support.get(), *sb = geometries[ub].support.get();
    const bool meshPair = geometries[ua].mesh || geometries[ub].mesh;
    if (sa != nullptr && sb != nullptr) {  // a proof of separation ends the pair here
      ++gjkTests;
      if (!gjkMayIntersect(*sa, hulls[ua].getTransform(), hints[2 * pair], *sb, hulls[ub].getTransform(),
                           hints[2 * pair + 1]))
        continue;
      // Not proved apart: hulls that touch (or nearly). FCL's GJK on the hulls would mostly
      // agree, at the cost of an EPA run; the meshes decide at once.
      if (meshPair && m.meshTest() == MeshTest::Hull) return true;
    }
    if (!meshPair || sa == nullptr || sb == nullptr) {
      result.clear();
      ++hullTests;
      fcl::collide(&hulls[ua], &hulls[ub], request, result);
      if (!result.isCollision()) continue;
      if (!meshPair || m.meshTest() == MeshTest::Hull) return true;
    }
    // The exact geometries (mesh BVHs need their world AABB for FCL's traversal set-up).
    meshes[ua].computeAABB();
    meshes[ub].computeAABB();
    result.clear();
    ++meshTests;
    fcl::collide(&meshes[ua], &meshes[ub], request, result);
    if (result.isCollision()) return true;
  }
  return false;
}

}  // namespace acyclic
