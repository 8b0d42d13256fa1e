#pragma once
// Private (scene and reachability): "does this convex shape intersect a triangle of this obstacle BVH". FCL's
// BVH-vs-shape collision fits an OBBRSS to the query shape (covariance + eigen decomposition)
// on every call and allocates its libccd objects for every triangle tested, which together
// cost most of a reachability check. This traversal uses a bounding box of the shape computed
// once, FCL's OBB overlap test on the obstacle's own OBBRSS tree, and libccd's MPR
// intersection test (what FCL's libccd solver runs for a shape-triangle query) with support
// functions written here: the same answers (tested against the scene's collide()), no
// allocation.
#include <ccd/ccd.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBB.h>
#include <fcl/math/bv/OBBRSS.h>

#include <cmath>
#include <vector>

#include "acyclic/core/types.hpp"

namespace acyclic::detail {

/// A box bounding a shape, in the shape's own frame S.
struct ShapeBox {
  Vec3 center = Vec3::Zero();
  Vec3 halfExtent = Vec3::Zero();
};

/// A convex query shape for libccd: a box (half extents), the convex hull of points, a cylinder
/// along z or a sphere, all given in the shape frame S and placed in the obstacle frame O by
/// (R, t).
struct CcdShape {
  const Vec3* points = nullptr;  ///< hull vertices in S (nullptr: a box, or the shape below)
  int count = 0;
  Vec3 half = Vec3::Zero();  ///< box half extents
  double radius = 0;         ///< > 0: a cylinder (halfLength > 0, along z) or a sphere (halfLength 0)
  double halfLength = 0;
  Vec3 centerS = Vec3::Zero();  ///< an interior point in S
  Mat3 R = Mat3::Identity();
  Vec3 t = Vec3::Zero();
};

struct CcdTriangle {
  Vec3 a, b, c;
};

inline void ccdShapeSupport(const void* obj, const ccd_vec3_t* dir, ccd_vec3_t* out) {
  const auto& s = *static_cast<const CcdShape*>(obj);
  const Vec3 d = s.R.transpose() * Vec3(dir->v[0], dir->v[1], dir->v[2]);
  Vec3 p;
  if (s.points) {
    int best = 0;
    double bestDot = s.points[0].dot(d);
    for (int i = 1; i < s.count; ++i) {
      const double v = s.points[i].dot(d);
      if (v > bestDot) bestDot = v, best = i;
    }
    p = s.points[best];
  } else if (s.radius > 0 && s.halfLength > 0) {
    const double r = std::hypot(d.x(), d.y());
    const double z = d.z() >= 0 ? s.halfLength : -s.halfLength;
    p = r > 0 ? Vec3(s.radius * d.x() / r, s.radius * d.y() / r, z) : Vec3(0, 0, z);
  } else if (s.radius > 0) {
    const double n = d.norm();
    p = n > 0 ? Vec3((s.radius / n) * d) : Vec3(0, 0, s.radius);
  } else {
    p = Vec3(d.x() >= 0 ? s.half.x() : -s.half.x(), d.y() >= 0 ? s.half.y() : -s.half.y(),
             d.z() >= 0 ? s.half.z() : -s.half.z());
  }
  const Vec3 w = s.R * p + s.t;
  out->v[0] = w.x(), out->v[1] = w.y(), out->v[2] = w.z();
}
inline void ccdShapeCenter(const void* obj, ccd_vec3_t* out) {
  const auto& s = *static_cast<const CcdShape*>(obj);
  const Vec3 w = s.R * s.centerS + s.t;
  out->v[0] = w.x(), out->v[1] = w.y(), out->v[2] = w.z();
}
inline void ccdTriangleSupport(const void* obj, const ccd_vec3_t* dir, ccd_vec3_t* out) {
  const auto& tr = *static_cast<const CcdTriangle*>(obj);
  const Vec3 d(dir->v[0], dir->v[1], dir->v[2]);
  const double da = tr.a.dot(d), db = tr.b.dot(d), dc = tr.c.dot(d);
  const Vec3& w = da >= db ? (da >= dc ? tr.a : tr.c) : (db >= dc ? tr.b : tr.c);
  out->v[0] = w.x(), out->v[1] = w.y(), out->v[2] = w.z();
}
inline void ccdTriangleCenter(const void* obj, ccd_vec3_t* out) {
  const auto& tr = *static_cast<const CcdTriangle*>(obj);
  const Vec3 w = (tr.a + tr.b + tr.c) / 3.0;
  out->v[0] = w.x(), out->v[1] = w.y(), out->v[2] = w.z();
}

/// A node's OBB (in the obstacle frame) for libccd, its extents widened by a margin.
struct CcdObb {
  Mat3 axis;
  Vec3 centre, extent;
};
inline void ccdObbSupport(const void* obj, const ccd_vec3_t* dir, ccd_vec3_t* out) {
  const auto& b = *static_cast<const CcdObb*>(obj);
  const Vec3 d(dir->v[0], dir->v[1], dir->v[2]);
  Vec3 w = b.centre;
  for (int k = 0; k < 3; ++k) w += (b.axis.col(k).dot(d) >= 0 ? b.extent[k] : -b.extent[k]) * b.axis.col(k);
  out->v[0] = w.x(), out->v[1] = w.y(), out->v[2] = w.z();
}
inline void ccdObbCenter(const void* obj, ccd_vec3_t* out) {
  const auto& b = *static_cast<const CcdObb*>(obj);
  out->v[0] = b.centre.x(), out->v[1] = b.centre.y(), out->v[2] = b.centre.z();
}

/// Accepts every triangle (the default leaf filter of firstIntersectingTriangle).
struct AnyTriangle {
  bool operator()(int) const { return true; }
};

/// Below this many triangles a node's OBB is not tested against the shape itself (the shape's
/// bounding box test only): the MPR test costs about as much as a triangle's.
constexpr int kShapeNodeTestMin = 16;

/// First triangle of `bvh` (placed at X_WO) intersecting `shape` (placed at X_WS) and accepted
/// by `accept(triangle)`, -1 if none. `stack` is reused scratch (no allocation once grown).
/// `shapeNodeTests`: nodes of at least kShapeNodeTestMin triangles whose OBB meets the
/// shape's box are also tested against the shape itself (MPR, OBB widened by 1e-5 m, ten
/// times libccd's tolerance), so that a large mesh under a large shape costs what the
/// triangles near the shape's surface cost, not what the triangles in its box cost. The
/// pruned subtrees hold no intersecting triangle: the first one found is the same either way.
template <class Accept = AnyTriangle>
inline int firstIntersectingTriangle(const fcl::BVHModel<fcl::OBBRSSd>& bvh, const Iso3& X_WO, CcdShape& shape,
                                     const Iso3& X_WS, const ShapeBox& box, std::vector<int>& stack,
                                     const Accept& accept = Accept(), bool shapeNodeTests = false) {
  if (bvh.num_tris <= 0) return -1;
  const Iso3 X_OS = X_WO.inverse() * X_WS;
  shape.R = X_OS.linear();
  shape.t = X_OS.translation();
  const Mat3& R = X_OS.linear();     // box axes in O (the box is axis-aligned in S)
  const Vec3 c = X_OS * box.center;  // box centre in O
  ccd_t ccd;
  CCD_INIT(&ccd);
  ccd.support1 = ccdShapeSupport;
  ccd.support2 = ccdTriangleSupport;
  ccd.center1 = ccdShapeCenter;
  ccd.center2 = ccdTriangleCenter;
  ccd.max_iterations = 500;  // FCL's libccd solver settings
  ccd.mpr_tolerance = 1e-6;
  CcdTriangle tri;
  ccd_t nodeCcd = ccd;
  nodeCcd.support2 = ccdObbSupport;
  nodeCcd.center2 = ccdObbCenter;
  CcdObb nodeBox;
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
      if (!accept(t)) continue;
      const fcl::Triangle& ids = bvh.tri_indices[t];
      tri.a = bvh.vertices[ids[0]];
      tri.b = bvh.vertices[ids[1]];
      tri.c = bvh.vertices[ids[2]];
      if (ccdMPRIntersect(&shape, &tri, &ccd)) return t;
    } else {
      if (shapeNodeTests && node.num_primitives >= kShapeNodeTestMin) {
        nodeBox.axis = obb.axis;
        nodeBox.centre = obb.To;
        nodeBox.extent = obb.extent.array() + 1e-5;
        if (!ccdMPRIntersect(&shape, &nodeBox, &nodeCcd)) continue;
      }
      stack.push_back(node.rightChild());
      stack.push_back(node.leftChild());
    }
  }
  return -1;
}

}  // namespace acyclic::detail
