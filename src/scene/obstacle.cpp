#include "acyclic/scene/obstacle.hpp"

#include <algorithm>
#include <cmath>

#include "acyclic/core/error.hpp"

namespace acyclic {

namespace {

// FCL's OBBRSS fitter fits each node's OBB and RSS to the covariance of its triangles (an
// eigen decomposition per node): 70 % of loading a 10^6-triangle mesh. Large meshes (scans,
// height fields, CAD exports) get axis-aligned ones instead: the OBB is the node's AABB, with
// its axes ordered by decreasing extent (column 0, FCL's split axis, the longest: the tree
// splits as a k-d tree would) and made a rotation; the RSS is the rectangle of its two longest
// sides swept by a sphere of its smallest half extent, which contains the box. Both contain
// the node's triangles, so every query answers exactly as with the fitted ones; only the
// traversal costs differ (a little more for meshes far from axis-aligned).
class AxisAlignedFitter final : public fcl::detail::BVFitterBase<fcl::OBBRSSd> {
 public:
  void set(fcl::Vector3d* vertices, fcl::Triangle* triangles, fcl::BVHModelType) override {
    vertices_ = vertices;
    triangles_ = triangles;
  }
  void set(fcl::Vector3d* vertices, fcl::Vector3d*, fcl::Triangle* triangles, fcl::BVHModelType type) override {
    set(vertices, triangles, type);
  }
  fcl::OBBRSSd fit(unsigned int* primitives, int count) override {
    Eigen::AlignedBox3d box;
    for (int i = 0; i < count; ++i) {
      const fcl::Triangle& t = triangles_[primitives[i]];
      for (int k = 0; k < 3; ++k) box.extend(vertices_[t[k]]);
    }
    const Vec3 c = box.center();
    const Vec3 e = 0.5 * box.sizes();
    int order[3] = {0, 1, 2};
    std::sort(order, order + 3, [&](int a, int b) { return e[a] > e[b]; });
    Mat3 A = Mat3::Zero();
    for (int j = 0; j < 3; ++j) A(order[j], j) = 1;
    if (A.determinant() < 0) A.col(2) = -A.col(2);
    fcl::OBBRSSd bv;
    bv.obb.axis = A;
    bv.obb.To = c;
    bv.obb.extent = Vec3(e[order[0]], e[order[1]], e[order[2]]);
    bv.rss.axis = A;
    bv.rss.l[0] = 2 * e[order[0]];
    bv.rss.l[1] = 2 * e[order[1]];
    bv.rss.r = e[order[2]];
    bv.rss.To = c - e[order[0]] * A.col(0) - e[order[1]] * A.col(1);
    return bv;
  }
  void clear() override {
    vertices_ = nullptr;
    triangles_ = nullptr;
  }

 private:
  fcl::Vector3d* vertices_ = nullptr;
  fcl::Triangle* triangles_ = nullptr;
};

std::shared_ptr<ObstacleBvh> buildBvh(const TriangleMesh& m) {
  auto bvh = std::make_shared<ObstacleBvh>();
  if (m.triangles.size() > kAxisAlignedBvhTriangles) bvh->bv_fitter = std::make_shared<AxisAlignedFitter>();
  std::vector<fcl::Vector3d> vertices(m.vertices.begin(), m.vertices.end());
  std::vector<fcl::Triangle> triangles;
  triangles.reserve(m.triangles.size());
  for (const auto& t : m.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  // One sub-model keeps the triangle indices of the mesh: FCL reports them as b1/b2.
  bvh->beginModel(static_cast<int>(triangles.size()), static_cast<int>(vertices.size()));
  bvh->addSubModel(vertices, triangles);
  bvh->endModel();
  bvh->computeLocalAABB();
  return bvh;
}

bool isFinite(const Iso3& X) { return X.matrix().allFinite(); }
}  // namespace

Obstacle::Obstacle(std::string name, TriangleMesh localMesh, const Iso3& X_WO, ObstacleKind kind)
    : name_(std::move(name)), kind_(kind), local_(std::move(localMesh)) {
  if (name_.empty()) throw InputError("", "name", "obstacle name must not be empty");
  if (local_.triangles.empty()) throw InputError("", name_, "obstacle has no triangles");
  const int nv = static_cast<int>(local_.vertices.size());
  for (const auto& v : local_.vertices)
    if (!v.allFinite()) throw InputError("", name_, "obstacle mesh has a non-finite vertex");
  for (const auto& t : local_.triangles)
    if ((t.array() < 0).any() || (t.array() >= nv).any())
      throw InputError("", name_, "obstacle mesh has a triangle index out of range");
  if (!isFinite(X_WO)) throw InputError("", name_, "obstacle pose is not finite");
  if (kind_ == ObstacleKind::Mesh) primitiveSize_ = local_.bounds().sizes();
  bvh_ = buildBvh(local_);
  object_ = std::make_unique<fcl::CollisionObjectd>(bvh_, X_WO);
  world_ = local_;
  setPose(X_WO);
}

Obstacle::Obstacle(const Obstacle& o)
    : name_(o.name_),
      kind_(o.kind_),
      primitiveSize_(o.primitiveSize_),
      sourcePath_(o.sourcePath_),
      sourceScale_(o.sourceScale_),
      X_WO_(o.X_WO_),
      local_(o.local_),
      world_(o.world_),
      normalsW_(o.normalsW_),
      boundsW_(o.boundsW_),
      friction_(o.friction_),
      contact_(o.contact_),
      bvh_(o.bvh_),
      object_(std::make_unique<fcl::CollisionObjectd>(o.bvh_, o.X_WO_)),
      index_(-1) {}

Obstacle& Obstacle::operator=(const Obstacle& o) {
  if (this != &o) {
    Obstacle copy(o);
    *this = std::move(copy);
  }
  return *this;
}

Obstacle Obstacle::box(std::string name, const Vec3& size, const Iso3& X_WO) {
  if (!size.allFinite() || (size.array() <= 0).any())
    throw InputError("", name, "box size must be three positive numbers");
  Obstacle o(std::move(name), makeBoxMesh(size), X_WO, ObstacleKind::Box);
  o.primitiveSize_ = size;
  return o;
}

Obstacle Obstacle::cylinder(std::string name, double radius, double length, const Iso3& X_WO) {
  if (!std::isfinite(radius) || radius <= 0) throw InputError("", name, "cylinder radius must be positive");
  if (!std::isfinite(length) || length <= 0) throw InputError("", name, "cylinder length must be positive");
  Obstacle o(std::move(name), makeCylinderMesh(radius, length, kCylinderFacets), X_WO, ObstacleKind::Cylinder);
  o.primitiveSize_ = Vec3(2 * radius, 2 * radius, length);
  return o;
}

void Obstacle::setFriction(std::optional<double> mu) {
  if (mu && (!std::isfinite(*mu) || *mu < 0)) throw InputError("", name_, "friction must be a finite number >= 0");
  friction_ = mu;
}

void Obstacle::setPose(const Iso3& X_WO) {
  if (!isFinite(X_WO)) throw InputError("", name_, "obstacle pose is not finite");
  X_WO_ = X_WO;
  boundsW_.setEmpty();
  for (std::size_t i = 0; i < local_.vertices.size(); ++i) {
    world_.vertices[i] = X_WO * local_.vertices[i];
    boundsW_.extend(world_.vertices[i]);
  }
  normalsW_.resize(world_.triangles.size());
  for (std::size_t i = 0; i < world_.triangles.size(); ++i) normalsW_[i] = world_.faceNormal(i);
  object_->setTransform(X_WO);
  object_->computeAABB();
}

}  // namespace acyclic
