#pragma once
/// @file
/// A boolean GJK (Gilbert, Johnson and Keerthi, IEEE J. Robotics and Automation 1988) that
/// answers "apart" only with a proof: a direction d along which the support of the Minkowski
/// difference A - B is negative, so that (a - b) . d < 0 for every a in A and b in B. Anything
/// else (the origin enclosed, no progress, the iteration cap) answers "may intersect". It is the
/// sound first stage of the limb sampling check (limb_self_collision.cpp): a pair it calls
/// apart is apart for every later stage (FCL on the hulls, then on the meshes), so adding it
/// changes no verdict, only the time.
///
/// Why not FCL's GJK: FCL 0.7's own solver (GST_INDEP) scans every vertex of a Convex in each
/// support call (a hull of a Talos link has 50-950 vertices: 40 us a test), and its libccd
/// solver walks the edges but allocates on every call. Here a polytope's support walks its
/// edge graph from the previous answer (a linear function has no local maximum on a convex
/// polytope's vertex graph that is not global), so a test costs a few dozen dot products.
#include <vector>

#include "acyclic/core/types.hpp"
#include "acyclic/reachability/convex_hull.hpp"

namespace acyclic {

/// A convex shape given by its support function, in its own frame.
class ConvexSupport {
 public:
  /// The vertices of `hull` with its edge graph (walked when there are more than 16).
  static ConvexSupport polytope(const ConvexPolytope& hull);
  static ConvexSupport box(const Vec3& halfExtents);
  static ConvexSupport sphere(double radius);
  /// A solid cylinder along z, centred on the origin.
  static ConvexSupport cylinder(double radius, double halfLength);

  /// A point of the shape farthest along `d` (local frame). `hint` is the vertex the walk starts
  /// from and is set to the one found (polytopes; any value in [0, vertexCount()) is valid).
  Vec3 support(const Vec3& d, int& hint) const;
  int vertexCount() const { return static_cast<int>(vertices_.size()); }
  /// A point inside (the vertex centroid; the origin for primitives).
  const Vec3& center() const { return center_; }

 private:
  std::vector<Vec3> vertices_;
  Vec3 center_ = Vec3::Zero();
  std::vector<int> start_;       ///< CSR: neighbours of vertex i are neighbours_[start_[i] .. start_[i+1])
  std::vector<int> neighbours_;  ///< empty: linear scan
  double radius_ = 0;            ///< sphere: a point swept by a ball
  double cylinderRadius_ = 0, halfLength_ = 0;
  bool cylinder_ = false;
};

/// False only when a separating direction of A (placed at Xa) and B (at Xb) was found: they
/// are then apart. True when they intersect or touch, and when maxIterations passed without a
/// proof either way. Allocates nothing. `hintA` / `hintB`: ConvexSupport::support's hints.
bool gjkMayIntersect(const ConvexSupport& a, const Iso3& Xa, int& hintA, const ConvexSupport& b, const Iso3& Xb,
                     int& hintB, int maxIterations = 48);

}  // namespace acyclic
