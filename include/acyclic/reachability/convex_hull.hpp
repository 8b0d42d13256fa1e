#pragma once
/// @file
/// Convex polytopes for the limb reachable volumes W^k (paper Appendix A): the convex hull of
/// a 3D point set (qhull), a conservative simplification to a bounded number of faces, and the
/// half-space point-in-hull test.
#include <vector>

#include "acyclic/core/error.hpp"
#include "acyclic/core/mesh.hpp"
#include "acyclic/core/types.hpp"

namespace acyclic {

/// A closed convex polytope given both as a triangle mesh (counter-clockwise seen from
/// outside, so TriangleMesh::faceNormal is the outward normal; the vertices are exactly the
/// polytope's vertices) and as half-spaces `planes[i] = (n, d)`: the polytope is
/// { x : n . x <= d for every plane }, n a unit outward normal; planes[i] belongs to
/// triangle i, followed by the planes of qhull facets of zero area (kept out of the mesh).
struct ConvexPolytope {
  TriangleMesh mesh;
  std::vector<Vec4> planes;  ///< (n_x, n_y, n_z, d), same order as mesh.triangles

  int faceCount() const { return static_cast<int>(mesh.triangles.size()); }
  int vertexCount() const { return static_cast<int>(mesh.vertices.size()); }
  bool empty() const { return mesh.triangles.empty(); }
  /// True when n . p <= d + tolerance for every plane.
  bool contains(const Vec3& p, double tolerance = 1e-9) const;
  /// max over planes of n . p - d: <= 0 inside; for outside points a lower bound of the
  /// distance to the polytope.
  double signedPlaneDistance(const Vec3& p) const;
  /// Enclosed volume (divergence theorem over the triangles).
  double volume() const;
};

/// Convex hull of `points` with qhull (triangulated output, `Qt`). Triangles of zero area are
/// kept out of the mesh but their half-spaces are kept.
/// @throws Error when fewer than 4 points are given or all of them lie in a plane (the hull
/// has no volume), with qhull's reason.
ConvexPolytope convexHull(const std::vector<Vec3>& points);

/// The intersection of two convex polytopes (empty when they do not overlap with a volume):
/// the hull of the vertices of each inside the other and of the points where the edges of each
/// cross the other's boundary (each edge clipped by the other's half-spaces).
ConvexPolytope intersectConvexPolytopes(const ConvexPolytope& a, const ConvexPolytope& b);

/// Share of `reference`'s volume that `hull` covers: volume(hull ∩ reference) / volume(reference),
/// in [0, 1]. The ROM quality measure (docs/reachability.md): a fast hull against the hull of
/// many more samples.
double hullCoverage(const ConvexPolytope& hull, const ConvexPolytope& reference);

/// Options of simplifyConvexHull.
struct HullSimplificationOptions {
  int maxFaces = 38;    ///< the paper uses 38 faces per HRP-2 limb; must be >= 4
  int candidates = 16;  ///< farthest vertices tried at each insertion step (the largest volume wins)
};

/// Conservative simplification (paper Appendix A): the hull of a subset of `hull`'s vertices,
/// so the result lies inside `hull` by construction, with at most `maxFaces` triangles.
/// Greedy insertion: start from a large tetrahedron of hull vertices, then repeatedly insert,
/// among the `candidates` vertices farthest outside the current polytope, the one giving the
/// largest volume while the face count stays <= maxFaces. Deterministic (ties by index).
/// Returns `hull` unchanged when it already has at most maxFaces faces.
/// @throws InputError when maxFaces < 4.
ConvexPolytope simplifyConvexHull(const ConvexPolytope& hull, const HullSimplificationOptions& options = {});

}  // namespace acyclic
