#pragma once
// Private (scene, reachability, contact, planner): the two bounding volume hierarchies an
// obstacle is stored with, behind one read-only node interface that the traversals of
// bvh_query.hpp, scene_query.cpp and candidate_retrieval.cpp are written against.
//
// - FCL's BVHModel<OBBRSSd> (fitted oriented boxes, 256 B per node, 2T - 1 nodes for T
//   triangles): every obstacle up to kCompactBvhTriangles triangles, so that FCL's own
//   queries (mesh-mesh, distances) and its exact node volumes serve the scenes of a few
//   thousand triangles.
// - AabbTree, this file: axis-aligned float boxes, 32 B per node, for larger meshes (a 10^6
//   triangle height field or scan: 64 MB instead of 512 MB). FCL cannot run its queries on it;
//   scene_query.cpp has the traversals (same leaf tests as FCL's: libccd for shapes,
//   fcl::detail::Intersect for triangle pairs, FCL's distance per triangle).
//
// Both trees have one triangle per leaf, node 0 the root, and the children of an inner node
// `left(i)` and `right(i)`; every node's box contains the triangles under it.
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>

#include <cstdint>
#include <vector>

#include "acyclic/core/mesh.hpp"
#include "acyclic/core/types.hpp"
#include "acyclic/scene/obstacle.hpp"

namespace acyclic::detail {

/// One node: the box [lo, hi] (rounded outwards from the exact double bounds, so it contains
/// its triangles), `count` triangles under it; a leaf (count 1) holds triangle `child`, an
/// inner node has its children at `child` and `child + 1`.
struct AabbNode {
  float lo[3];
  float hi[3];
  std::int32_t child;
  std::int32_t count;
};
static_assert(sizeof(AabbNode) == 32, "AabbNode is 32 bytes");

/// The compact hierarchy of a large obstacle, built once from its local mesh (frame O).
struct AabbTree {
  std::vector<AabbNode> nodes;
  /// Top-down: each node splits at the mean of its triangles' centroids along its box's longest
  /// axis (FCL's default rule), by halves of the index range when that leaves a side empty.
  static AabbTree build(const TriangleMesh& mesh);
};

inline const Mat3& identityAxes() {
  static const Mat3 I = Mat3::Identity();
  return I;
}

/// An obstacle's FCL hierarchy as the traversals read it; triangles from the obstacle's local
/// mesh (the same vertices FCL holds).
class FclBvhView {
 public:
  FclBvhView(const ObstacleBvh& bvh, const TriangleMesh& local)
      : m_(&bvh), v_(local.vertices.data()), t_(local.triangles.data()) {}
  int triangles() const { return m_->num_tris; }
  bool leaf(int i) const { return m_->getBV(i).isLeaf(); }
  int primitive(int i) const { return m_->getBV(i).primitiveId(); }
  int left(int i) const { return m_->getBV(i).leftChild(); }
  int right(int i) const { return m_->getBV(i).rightChild(); }
  int count(int i) const { return m_->getBV(i).num_primitives; }
  const Mat3& axis(int i) const { return m_->getBV(i).bv.obb.axis; }
  const Vec3& centre(int i) const { return m_->getBV(i).bv.obb.To; }
  const Vec3& extent(int i) const { return m_->getBV(i).bv.obb.extent; }
  const Vec3& vertex(int t, int k) const { return v_[t_[t][k]]; }

 private:
  const ObstacleBvh* m_;
  const Vec3* v_;
  const Vec3i* t_;
};

/// An obstacle's AabbTree, same interface (axes: the identity).
class AabbBvhView {
 public:
  AabbBvhView(const AabbTree& tree, const TriangleMesh& local)
      : n_(tree.nodes.data()),
        size_(static_cast<int>(local.triangles.size())),
        v_(local.vertices.data()),
        t_(local.triangles.data()) {}
  int triangles() const { return size_; }
  bool leaf(int i) const { return n_[i].count == 1; }
  int primitive(int i) const { return n_[i].child; }
  int left(int i) const { return n_[i].child; }
  int right(int i) const { return n_[i].child + 1; }
  int count(int i) const { return n_[i].count; }
  const Mat3& axis(int) const { return identityAxes(); }
  Vec3 centre(int i) const {
    const AabbNode& n = n_[i];
    return Vec3(0.5 * (double(n.lo[0]) + n.hi[0]), 0.5 * (double(n.lo[1]) + n.hi[1]),
                0.5 * (double(n.lo[2]) + n.hi[2]));
  }
  Vec3 extent(int i) const {
    const AabbNode& n = n_[i];
    return Vec3(0.5 * (double(n.hi[0]) - n.lo[0]), 0.5 * (double(n.hi[1]) - n.lo[1]),
                0.5 * (double(n.hi[2]) - n.lo[2]));
  }
  Vec3 lo(int i) const { return Vec3(n_[i].lo[0], n_[i].lo[1], n_[i].lo[2]); }
  Vec3 hi(int i) const { return Vec3(n_[i].hi[0], n_[i].hi[1], n_[i].hi[2]); }
  const Vec3& vertex(int t, int k) const { return v_[t_[t][k]]; }

 private:
  const AabbNode* n_;
  int size_;
  const Vec3* v_;
  const Vec3i* t_;
};

/// Calls f(view) with the obstacle's hierarchy (FclBvhView or AabbBvhView).
template <class F>
decltype(auto) withBvh(const Obstacle& o, F&& f) {
  if (const AabbTree* tree = o.aabbTree()) return f(AabbBvhView(*tree, o.localMesh()));
  return f(FclBvhView(*o.bvh(), o.localMesh()));
}

}  // namespace acyclic::detail
