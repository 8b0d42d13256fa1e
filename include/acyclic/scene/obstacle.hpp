#pragma once
/// @file
/// One obstacle of a scene: a triangle mesh (loaded with assimp or tessellated from a
/// primitive) with its pose, per-triangle outward normals, and the bounding volume hierarchy
/// used for collision and distance queries (FCL's OBBRSS tree, or a compact axis-aligned one for
/// meshes of more than kCompactBvhTriangles triangles). Obstacles are the contact surfaces of the paper's
/// Section V (candidate contacts "within epsilon of an obstacle") and the obstacles the
/// reachability condition (eq. 5) and the collision checks of Algorithm 1 avoid.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "acyclic/core/error.hpp"
#include "acyclic/core/mesh.hpp"
#include "acyclic/core/types.hpp"
#include "acyclic/detail/fcl_fwd.hpp"

namespace acyclic {

/// Where an obstacle's triangles came from (kept for writing scenes back and for viewers).
enum class ObstacleKind { Mesh, Box, Cylinder };

/// Number of side facets a cylinder obstacle is tessellated into. The polygon is inscribed:
/// its faces lie at most r (1 - cos(pi / 32)) = 0.48% of r inside the true surface.
/// A cylinder has 4 * kCylinderFacets = 128 triangles (sides, and both caps as fans).
constexpr int kCylinderFacets = 32;

/// Obstacles with more triangles than this are stored with a compact hierarchy of axis-aligned
/// float boxes (32 B per node, 64 B per triangle) instead of FCL's BVHModel<OBBRSSd> (512 B per
/// triangle): a 10^6-triangle terrain or scan then fits in about 140 MB with its meshes. The
/// scene's queries give the same answers on both (the same exact leaf tests; the order in which
/// the triangles are met may differ, hence which one of several intersecting triangles a
/// first-hit query names). See docs/scene-format.md.
constexpr std::size_t kCompactBvhTriangles = 65536;

/// Which hierarchy an obstacle is stored with. Automatic: by kCompactBvhTriangles; the others
/// force one (tests compare the two on the same mesh).
enum class BvhLayout { Automatic, Fcl, Compact };

namespace detail {
struct AabbTree;
}

/// The BVH type every obstacle is stored as (FCL's OBBRSS: OBB for overlap tests, RSS for
/// distance, the combination FCL recommends for both kinds of query).
using ObstacleBvh = fcl::BVHModel<fcl::OBBRSSd>;

/// An obstacle: its triangles in its own frame O (immutable after construction, the BVH is
/// built once from them) and in the world frame W (recomputed when the pose X_WO changes),
/// per-triangle outward unit normals in W, and an fcl::CollisionObjectd holding the hierarchy (or its bounds) and
/// X_WO. Every obstacle, primitives included, is a triangle mesh in the queries: collision is
/// therefore surface based (an object entirely inside a closed obstacle does not collide,
/// see docs/scene-format.md), and every hit names a triangle.
///
/// Obstacles are built here and then handed to a Scene, which owns them and keeps the pose
/// and the broad phase consistent (change poses through Scene::setPose).
class Obstacle {
 public:
  /// A mesh obstacle. `localMesh` is in the obstacle frame O (already scaled), X_WO places it.
  /// @throws InputError when the name is empty, the mesh has no triangle, or a vertex or the
  /// pose is not finite.
  Obstacle(std::string name, TriangleMesh localMesh, const Iso3& X_WO = Iso3::Identity(),
           ObstacleKind kind = ObstacleKind::Mesh, BvhLayout layout = BvhLayout::Automatic);

  /// A box of full size `size` (all > 0) centred on O: exactly 12 triangles.
  static Obstacle box(std::string name, const Vec3& size, const Iso3& X_WO = Iso3::Identity());
  /// A cylinder along the z axis of O, centred on O (radius, length > 0): kCylinderFacets
  /// side facets, 4 * kCylinderFacets triangles.
  static Obstacle cylinder(std::string name, double radius, double length, const Iso3& X_WO = Iso3::Identity());

  /// Copies share the (immutable) BVH and get their own collision object, not in any scene.
  Obstacle(const Obstacle& other);
  Obstacle& operator=(const Obstacle& other);
  Obstacle(Obstacle&&) noexcept;
  Obstacle& operator=(Obstacle&&) noexcept;
  ~Obstacle();

  const std::string& name() const { return name_; }
  ObstacleKind kind() const { return kind_; }
  /// Box: full size; cylinder: (2 r, 2 r, length); mesh: the size of the local bounds.
  const Vec3& primitiveSize() const { return primitiveSize_; }
  /// For mesh obstacles loaded from a file: the resolved path and scale (empty otherwise).
  const std::string& sourcePath() const { return sourcePath_; }
  const Vec3& sourceScale() const { return sourceScale_; }
  void setSource(std::string path, const Vec3& scale) {
    sourcePath_ = std::move(path);
    sourceScale_ = scale;
  }

  /// X_WO: pose of the obstacle frame in the world.
  const Iso3& pose() const { return X_WO_; }
  /// Triangles in the obstacle frame O (the BVH's triangles, same indices).
  const TriangleMesh& localMesh() const { return local_; }
  /// The same triangles in the world frame W (same indices). At the identity pose this is
  /// localMesh() itself (one copy of a large scene's triangles).
  const TriangleMesh& worldMesh() const { return worldIsLocal_ ? local_ : world_; }
  /// Outward unit normal of each triangle in W (zero for a degenerate triangle); size = triangleCount().
  const std::vector<Vec3>& worldNormals() const { return normalsW_; }
  std::size_t triangleCount() const { return local_.triangles.size(); }
  /// World-frame axis-aligned bounds of the triangles.
  const Eigen::AlignedBox3d& bounds() const { return boundsW_; }

  /// Friction coefficient of this surface; empty: the problem's default applies.
  const std::optional<double>& friction() const { return friction_; }
  /// @throws InputError unless mu is finite and >= 0.
  void setFriction(std::optional<double> mu);
  /// True (default): usable as a contact surface; false: only an obstacle to avoid.
  bool contact() const { return contact_; }
  void setContact(bool c) { contact_ = c; }

  /// FCL's BVH built once from localMesh(), in frame O (copies of an obstacle share it); null
  /// for an obstacle stored with the compact hierarchy (aabbTree()).
  const std::shared_ptr<ObstacleBvh>& bvh() const { return bvh_; }
  /// The compact hierarchy (frame O) of a large obstacle, null otherwise. Exactly one of bvh()
  /// and aabbTree() is set.
  const detail::AabbTree* aabbTree() const { return tree_.get(); }
  /// The FCL object (X_WO, AABB up to date) the scene's broad phase holds. Its geometry is the
  /// BVH, or for a compact obstacle a placeholder holding only the bounds: FCL's own collide and
  /// distance do not apply to it; the scene queries (scene_query.hpp) do.
  const fcl::CollisionObjectd& collisionObject() const { return *object_; }

  /// Index of this obstacle in its scene (-1 before it is added). Indices are dense and
  /// shift down when an earlier obstacle is removed.
  int index() const { return index_; }

 private:
  friend class Scene;
  void setPose(const Iso3& X_WO);  // world mesh, normals, bounds, FCL transform + AABB

  std::string name_;
  ObstacleKind kind_;
  Vec3 primitiveSize_ = Vec3::Zero();
  std::string sourcePath_;
  Vec3 sourceScale_ = Vec3::Ones();
  Iso3 X_WO_ = Iso3::Identity();
  TriangleMesh local_, world_;  // world_ empty while worldIsLocal_
  bool worldIsLocal_ = false;
  std::vector<Vec3> normalsW_;
  Eigen::AlignedBox3d boundsW_;
  std::optional<double> friction_;
  bool contact_ = true;
  std::shared_ptr<ObstacleBvh> bvh_;
  std::shared_ptr<const detail::AabbTree> tree_;
  std::shared_ptr<fcl::CollisionGeometryd> geometry_;  // bvh_, or the bounds of tree_
  // unique_ptr: the broad phase and FCL results keep pointers to the object; Scene stores
  // obstacles behind pointers too, but this keeps a moved Obstacle's object address stable.
  std::unique_ptr<fcl::CollisionObjectd> object_;
  int index_ = -1;
};

}  // namespace acyclic
