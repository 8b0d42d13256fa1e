#pragma once
// Private: "does this convex shape intersect a triangle of this obstacle BVH", with a
// bounding box of the shape computed once instead of per query. FCL's BVH-vs-shape collision
// fits an OBBRSS to the shape (covariance + eigen decomposition) on every call, which cost
// 35-50% of a reachability check; this traversal uses FCL's OBB overlap test and its
// shape-triangle GJK (libccd) at the leaves, so the answer is FCL's, only cheaper to get.
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBB.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/detail/gjk_solver_libccd.h>

#include <vector>

#include "acyclic/core/types.hpp"

namespace acyclic::detail {

/// A box bounding a shape, in the shape's own frame S.
struct ShapeBox {
  Vec3 center = Vec3::Zero();
  Vec3 halfExtent = Vec3::Zero();
};

/// First triangle of `bvh` (placed at X_WO) intersecting `shape` (placed at X_WS), -1 if none.
/// `stack` is reused scratch (no allocation once grown).
template <class Shape>
int firstIntersectingTriangle(const fcl::BVHModel<fcl::OBBRSSd>& bvh, const Iso3& X_WO, const Shape& shape,
                              const Iso3& X_WS, const ShapeBox& box,
                              const fcl::detail::GJKSolver_libccd<double>& solver, std::vector<int>& stack) {
  if (bvh.num_tris <= 0) return -1;
  const Iso3 X_OS = X_WO.inverse() * X_WS;
  fcl::Transform3d tf = fcl::Transform3d::Identity();
  tf.linear() = X_OS.linear();
  tf.translation() = X_OS.translation();
  const Mat3& R = X_OS.linear();     // box axes in O (the box is axis-aligned in S)
  const Vec3 c = X_OS * box.center;  // box centre in O
  stack.clear();
  stack.push_back(0);
  while (!stack.empty()) {
    const int i = stack.back();
    stack.pop_back();
    const auto& node = bvh.getBV(i);
    const fcl::OBBd& obb = node.bv.obb;
    const Mat3 B = obb.axis.transpose() * R;
    const Vec3 T = obb.axis.transpose() * (c - obb.To);
    // As fcl::OBB::overlap: (B, T) places the shape box in the node box's frame; the node's
    // half extents come first (FCL's comment on obbDisjoint has the two the other way round).
    if (fcl::obbDisjoint<double>(B, T, obb.extent, box.halfExtent)) continue;
    if (node.isLeaf()) {
      const int t = node.primitiveId();
      const fcl::Triangle& tri = bvh.tri_indices[t];
      if (solver.shapeTriangleIntersect(shape, tf, bvh.vertices[tri[0]], bvh.vertices[tri[1]], bvh.vertices[tri[2]])) {
        return t;
      }
    } else {
      stack.push_back(node.rightChild());
      stack.push_back(node.leftChild());
    }
  }
  return -1;
}

}  // namespace acyclic::detail
