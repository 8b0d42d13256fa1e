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
#include <limits>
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

/// First triangle of `bvh` (an FclBvhView or AabbBvhView of obstacle_bvh.hpp, placed at X_WO) intersecting `shape`
/// (placed at X_WS) and accepted by `accept(triangle)`, -1 if none. `stack` is reused scratch (no allocation once
/// grown). `shapeNodeTests`: nodes of at least kShapeNodeTestMin triangles whose OBB meets the shape's box are also
/// tested against the shape itself (MPR, OBB widened by 1e-5 m, ten times libccd's tolerance), so that a large mesh
/// under a large shape costs what the triangles near the shape's surface cost, not what the triangles in its box cost.
/// The pruned subtrees hold no intersecting triangle: the first one found is the same either way.
template <class Accept = AnyTriangle, class Tree>
inline int firstIntersectingTriangle(const Tree& bvh, const Iso3& X_WO, CcdShape& shape, const Iso3& X_WS,
                                     const ShapeBox& box, std::vector<int>& stack, const Accept& accept = Accept(),
                                     bool shapeNodeTests = false) {
  if (bvh.triangles() <= 0) return -1;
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
    const Mat3& axis = bvh.axis(i);
    const auto& centre = bvh.centre(i);
    const auto& extent = bvh.extent(i);
    const Mat3 B = axis.transpose() * R;
    const Vec3 T = axis.transpose() * (c - centre);
    // As fcl::OBB::overlap: (B, T) places the shape box in the node box's frame; the node's
    // half extents come first (FCL's comment on obbDisjoint has the two the other way round).
    if (fcl::obbDisjoint<double>(B, T, extent, box.halfExtent)) continue;
    if (bvh.leaf(i)) {
      const int t = bvh.primitive(i);
      if (!accept(t)) continue;
      tri.a = bvh.vertex(t, 0);
      tri.b = bvh.vertex(t, 1);
      tri.c = bvh.vertex(t, 2);
      if (ccdMPRIntersect(&shape, &tri, &ccd)) return t;
    } else {
      if (shapeNodeTests && bvh.count(i) >= kShapeNodeTestMin) {
        nodeBox.axis = axis;
        nodeBox.centre = centre;
        nodeBox.extent = extent.array() + 1e-5;
        if (!ccdMPRIntersect(&shape, &nodeBox, &nodeCcd)) continue;
      }
      stack.push_back(bvh.right(i));
      stack.push_back(bvh.left(i));
    }
  }
  return -1;
}

/// The extreme points of the intersection of triangles P and Q (a convex set: a segment, a
/// point or, for coplanar triangles, a polygon): at most 6 points written to `out`, 0 when the
/// triangles are disjoint or one is degenerate (no plane). Every point of P and Q in common
/// lies in the convex hull of these points, so "P and Q touch only inside a convex region" is
/// "these points are inside it". Non-coplanar: each triangle cut by the other's plane gives a
/// segment on the planes' common line, and the overlap of the two segments is the answer;
/// parallel planes (within 1e-9 rad; the triangles are then coplanar up to that angle times
/// their size): P clipped by the planes through Q's edges normal to Q (Sutherland-Hodgman).
/// Distances to a plane below 1e-12 m count as on it.
inline int triangleIntersection(const Vec3 (&P)[3], const Vec3 (&Q)[3], Vec3 (&out)[6]) {
  const Vec3 nP = (P[1] - P[0]).cross(P[2] - P[0]);
  const Vec3 nQ = (Q[1] - Q[0]).cross(Q[2] - Q[0]);
  const double lP = nP.norm(), lQ = nQ.norm();
  if (!(lP > 0) || !(lQ > 0)) return 0;
  const Vec3 uP = nP / lP, uQ = nQ / lQ;
  constexpr double kOn = 1e-12;
  double dP[3], dQ[3];
  for (int i = 0; i < 3; ++i) {
    dP[i] = uQ.dot(P[i] - Q[0]);
    dQ[i] = uP.dot(Q[i] - P[0]);
    if (std::abs(dP[i]) < kOn) dP[i] = 0;
    if (std::abs(dQ[i]) < kOn) dQ[i] = 0;
  }
  auto oneSide = [](const double(&d)[3]) {
    return (d[0] > 0 && d[1] > 0 && d[2] > 0) || (d[0] < 0 && d[1] < 0 && d[2] < 0);
  };
  if (oneSide(dP) || oneSide(dQ)) return 0;
  Vec3 dir = uP.cross(uQ);
  const double sinAngle = dir.norm();
  if (sinAngle < 1e-9) {
    // Coplanar: clip P by the half-planes of Q's edges (inward side of each edge in the plane).
    Vec3 a[9], b[9];
    int na = 3;
    for (int i = 0; i < 3; ++i) a[i] = P[i];
    for (int e = 0; e < 3 && na > 0; ++e) {
      const Vec3& q0 = Q[e];
      const Vec3& q1 = Q[(e + 1) % 3];
      const Vec3 inward = uQ.cross(q1 - q0);  // points into Q for a counter-clockwise Q about uQ
      int nb = 0;
      for (int i = 0; i < na; ++i) {
        const Vec3& x = a[i];
        const Vec3& y = a[(i + 1) % na];
        const double sx = inward.dot(x - q0), sy = inward.dot(y - q0);
        if (sx >= 0) b[nb++] = x;
        if ((sx > 0 && sy < 0) || (sx < 0 && sy > 0)) b[nb++] = x + (y - x) * (sx / (sx - sy));
      }
      na = nb;
      for (int i = 0; i < na; ++i) a[i] = b[i];
    }
    const int n = na < 6 ? na : 6;  // clipping a triangle by three lines keeps at most 6 vertices
    for (int i = 0; i < n; ++i) out[i] = a[i];
    return n;
  }
  dir /= sinAngle;
  // Each triangle's crossing of the other's plane: points of its edges (and vertices) there,
  // ordered along the common line `dir`.
  auto cut = [&](const Vec3(&T)[3], const double(&d)[3], Vec3& lo, Vec3& hi, double& tlo, double& thi) {
    tlo = std::numeric_limits<double>::infinity();
    thi = -tlo;
    auto add = [&](const Vec3& x) {
      const double t = dir.dot(x);
      if (t < tlo) tlo = t, lo = x;
      if (t > thi) thi = t, hi = x;
    };
    for (int i = 0; i < 3; ++i) {
      const int j = (i + 1) % 3;
      if (d[i] == 0) add(T[i]);
      if ((d[i] > 0 && d[j] < 0) || (d[i] < 0 && d[j] > 0)) add(T[i] + (T[j] - T[i]) * (d[i] / (d[i] - d[j])));
    }
    return tlo <= thi;
  };
  Vec3 pLo, pHi, qLo, qHi;
  double tpLo, tpHi, tqLo, tqHi;
  if (!cut(P, dP, pLo, pHi, tpLo, tpHi) || !cut(Q, dQ, qLo, qHi, tqLo, tqHi)) return 0;
  constexpr double tol = 1e-12;
  if (tpLo > tqHi + tol || tqLo > tpHi + tol) return 0;
  out[0] = tpLo >= tqLo ? pLo : qLo;
  out[1] = tpHi <= tqHi ? pHi : qHi;
  return 2;
}

/// Mesh against mesh, for the contact-zone rule: the intersection points
/// (triangleIntersection) of every intersecting (obstacle triangle, mesh triangle) pair,
/// except under the mesh's BVH nodes that `skip(centre_W, radius)` rules out: a node whose
/// bounding ball (its OBB's centre and half diagonal) the caller knows to be acceptable is not
/// descended, which is exact since the points lie on the mesh's triangles.
/// `visit(obstacleTriangle, meshTriangle, point_W)` returns true to stop; the function returns
/// true when a visit stopped it. `stack` is reused scratch (no allocation once grown).
template <class Tree, class Skip, class Visit>
inline bool meshContacts(const Tree& obstacle, const Iso3& X_WO, const fcl::BVHModel<fcl::OBBRSSd>& mesh,
                         const Iso3& X_WM, std::vector<std::pair<int, int>>& stack, const Skip& skip,
                         const Visit& visit) {
  if (obstacle.triangles() <= 0 || mesh.num_tris <= 0) return false;
  const Iso3 X_OM = X_WO.inverse() * X_WM;
  const Mat3& R = X_OM.linear();
  auto skipped = [&](int m) {
    const fcl::OBBd& b = mesh.getBV(m).bv.obb;
    return skip(Vec3(X_WM * b.To), b.extent.norm());
  };
  stack.clear();
  if (skipped(0)) return false;
  stack.emplace_back(0, 0);
  Vec3 points[6];
  while (!stack.empty()) {
    const auto [o, m] = stack.back();
    stack.pop_back();
    const auto& mn = mesh.getBV(m);
    const Mat3& oAxis = obstacle.axis(o);
    const auto& oCentre = obstacle.centre(o);
    const auto& oExtent = obstacle.extent(o);
    const fcl::OBBd& mb = mn.bv.obb;
    // (B, T) places the mesh node's box in the obstacle node's box frame (as in
    // firstIntersectingTriangle: the obstacle node's half extents first).
    const Mat3 B = oAxis.transpose() * R * mb.axis;
    const Vec3 T = oAxis.transpose() * (X_OM * mb.To - oCentre);
    if (fcl::obbDisjoint<double>(B, T, oExtent, mb.extent)) continue;
    const bool oLeaf = obstacle.leaf(o), mLeaf = mn.isLeaf();
    if (oLeaf && mLeaf) {
      const int ot = obstacle.primitive(o), mt = mn.primitiveId();
      const fcl::Triangle& mi = mesh.tri_indices[mt];
      const Vec3 Pt[3] = {obstacle.vertex(ot, 0), obstacle.vertex(ot, 1), obstacle.vertex(ot, 2)};
      const Vec3 Qt[3] = {X_OM * mesh.vertices[mi[0]], X_OM * mesh.vertices[mi[1]], X_OM * mesh.vertices[mi[2]]};
      const int count = triangleIntersection(Pt, Qt, points);
      for (int k = 0; k < count; ++k)
        if (visit(ot, mt, Vec3(X_WO * points[k]))) return true;
      continue;
    }
    // Descend the larger node (FCL's rule), the mesh's children only where not skipped.
    if (mLeaf || (!oLeaf && oExtent.squaredNorm() > mb.extent.squaredNorm())) {
      stack.emplace_back(obstacle.right(o), m);
      stack.emplace_back(obstacle.left(o), m);
    } else {
      if (!skipped(mn.rightChild())) stack.emplace_back(o, mn.rightChild());
      if (!skipped(mn.leftChild())) stack.emplace_back(o, mn.leftChild());
    }
  }
  return false;
}

}  // namespace acyclic::detail
