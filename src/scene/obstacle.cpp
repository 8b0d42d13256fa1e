#include "acyclic/scene/obstacle.hpp"

#include <cmath>

#include "acyclic/core/error.hpp"

namespace acyclic {

namespace {
std::shared_ptr<ObstacleBvh> buildBvh(const TriangleMesh& m) {
  auto bvh = std::make_shared<ObstacleBvh>();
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
