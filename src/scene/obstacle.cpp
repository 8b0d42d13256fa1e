#include "acyclic/scene/obstacle.hpp"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision_object.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "acyclic/core/error.hpp"
#include "scene/obstacle_bvh.hpp"

namespace acyclic {

namespace {

// Rounded outwards to float, with a margin far above double rounding (1e-7 relative), so
// that the double arithmetic of a traversal on the box never cuts a triangle off.
// (Beyond float's range: the largest float, or an infinity, still on the safe side.)
float floatBelow(double d) {
  constexpr double kMax = std::numeric_limits<float>::max();
  const double t = d - 1e-7 * (1 + std::abs(d));
  if (t > kMax) return std::numeric_limits<float>::max();
  if (t < -kMax) return -std::numeric_limits<float>::infinity();
  float f = static_cast<float>(t);
  if (static_cast<double>(f) > t) f = std::nextafter(f, -std::numeric_limits<float>::infinity());
  return f;
}
float floatAbove(double d) {
  constexpr double kMax = std::numeric_limits<float>::max();
  const double t = d + 1e-7 * (1 + std::abs(d));
  if (t < -kMax) return -std::numeric_limits<float>::max();
  if (t > kMax) return std::numeric_limits<float>::infinity();
  float f = static_cast<float>(t);
  if (static_cast<double>(f) < t) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  return f;
}

// The broad-phase stand-in of a compact obstacle: its local bounds, nothing FCL can query.
class BoundsGeometry final : public fcl::CollisionGeometryd {
 public:
  explicit BoundsGeometry(const Eigen::AlignedBox3d& b) : box_(b) { computeLocalAABB(); }
  void computeLocalAABB() override {
    aabb_local = fcl::AABBd(box_.min(), box_.max());
    aabb_center = aabb_local.center();
    aabb_radius = (aabb_local.min_ - aabb_center).norm();
  }
  fcl::NODE_TYPE getNodeType() const override { return fcl::BV_UNKNOWN; }
  fcl::OBJECT_TYPE getObjectType() const override { return fcl::OT_UNKNOWN; }

 private:
  Eigen::AlignedBox3d box_;
};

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

namespace detail {

AabbTree AabbTree::build(const TriangleMesh& m) {
  AabbTree tree;
  const int n = static_cast<int>(m.triangles.size());
  if (n == 0) return tree;
  std::vector<int> order(static_cast<std::size_t>(n));
  std::vector<float> centroid(3 * static_cast<std::size_t>(n));
  for (int t = 0; t < n; ++t) {
    order[static_cast<std::size_t>(t)] = t;
    const Vec3i& tri = m.triangles[static_cast<std::size_t>(t)];
    const Vec3 c = (m.vertices[static_cast<std::size_t>(tri[0])] + m.vertices[static_cast<std::size_t>(tri[1])] +
                    m.vertices[static_cast<std::size_t>(tri[2])]) /
                   3.0;
    for (int k = 0; k < 3; ++k) centroid[3 * static_cast<std::size_t>(t) + k] = static_cast<float>(c[k]);
  }
  tree.nodes.reserve(2 * static_cast<std::size_t>(n) - 1);
  tree.nodes.push_back(AabbNode{});
  struct Task {
    int node, begin, end;
  };
  std::vector<Task> tasks{{0, 0, n}};
  while (!tasks.empty()) {
    const Task task = tasks.back();
    tasks.pop_back();
    Eigen::AlignedBox3d box;
    double mean[3] = {0, 0, 0};
    for (int i = task.begin; i < task.end; ++i) {
      const int t = order[static_cast<std::size_t>(i)];
      const Vec3i& tri = m.triangles[static_cast<std::size_t>(t)];
      for (int k = 0; k < 3; ++k) box.extend(m.vertices[static_cast<std::size_t>(tri[k])]);
      for (int k = 0; k < 3; ++k) mean[k] += centroid[3 * static_cast<std::size_t>(t) + k];
    }
    AabbNode& node = tree.nodes[static_cast<std::size_t>(task.node)];
    for (int k = 0; k < 3; ++k) {
      node.lo[k] = floatBelow(box.min()[k]);
      node.hi[k] = floatAbove(box.max()[k]);
    }
    const int count = task.end - task.begin;
    node.count = count;
    if (count == 1) {
      node.child = order[static_cast<std::size_t>(task.begin)];
      continue;
    }
    int axis = 0;
    box.sizes().maxCoeff(&axis);
    const double split = mean[axis] / count;
    auto key = [&](int t) { return centroid[3 * static_cast<std::size_t>(t) + static_cast<std::size_t>(axis)]; };
    int* first = order.data() + task.begin;
    int* last = order.data() + task.end;
    int* mid = std::partition(first, last, [&](int t) { return key(t) < split; });
    if (mid == first || mid == last) {
      mid = first + count / 2;
      std::nth_element(first, mid, last, [&](int a, int b) { return key(a) < key(b) || (key(a) == key(b) && a < b); });
    }
    const int left = static_cast<int>(tree.nodes.size());
    node.child = left;  // `node` is not used past this point: push_back may move it
    tree.nodes.push_back(AabbNode{});
    tree.nodes.push_back(AabbNode{});
    const int m1 = static_cast<int>(mid - order.data());
    tasks.push_back({left + 1, m1, task.end});
    tasks.push_back({left, task.begin, m1});
  }
  return tree;
}

}  // namespace detail

Obstacle::Obstacle(std::string name, TriangleMesh localMesh, const Iso3& X_WO, ObstacleKind kind, BvhLayout layout)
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
  const bool compact = layout == BvhLayout::Compact ||
                       (layout == BvhLayout::Automatic && local_.triangles.size() > kCompactBvhTriangles);
  if (compact) {
    tree_ = std::make_shared<const detail::AabbTree>(detail::AabbTree::build(local_));
    geometry_ = std::make_shared<BoundsGeometry>(local_.bounds());
  } else {
    bvh_ = buildBvh(local_);
    geometry_ = bvh_;
  }
  object_ = std::make_unique<fcl::CollisionObjectd>(geometry_, X_WO);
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
      worldIsLocal_(o.worldIsLocal_),
      normalsW_(o.normalsW_),
      boundsW_(o.boundsW_),
      friction_(o.friction_),
      contact_(o.contact_),
      bvh_(o.bvh_),
      tree_(o.tree_),
      geometry_(o.geometry_),
      object_(std::make_unique<fcl::CollisionObjectd>(o.geometry_, o.X_WO_)),
      index_(-1) {}

Obstacle::Obstacle(Obstacle&&) noexcept = default;
Obstacle& Obstacle::operator=(Obstacle&&) noexcept = default;
Obstacle::~Obstacle() = default;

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
  worldIsLocal_ = X_WO.matrix() == Eigen::Matrix4d::Identity();
  if (worldIsLocal_) {
    world_ = TriangleMesh();
    boundsW_ = local_.bounds();
  } else {
    if (world_.triangles.size() != local_.triangles.size()) {
      world_.triangles = local_.triangles;
      world_.vertices.resize(local_.vertices.size());
    }
    for (std::size_t i = 0; i < local_.vertices.size(); ++i) {
      world_.vertices[i] = X_WO * local_.vertices[i];
      boundsW_.extend(world_.vertices[i]);
    }
  }
  const TriangleMesh& world = worldMesh();
  normalsW_.resize(world.triangles.size());
  for (std::size_t i = 0; i < world.triangles.size(); ++i) normalsW_[i] = world.faceNormal(i);
  object_->setTransform(X_WO);
  object_->computeAABB();
}

}  // namespace acyclic
