#pragma once
/// @file
/// The layout of CandidateQueryData, the reusable scratch of candidate retrieval
/// (contact/candidate_retrieval.hpp): internals of src/contact/candidate_retrieval.cpp, public only
/// because the caller owns the scratch (one per thread, no allocation once warm). Not an API:
/// fields change with the retrieval's implementation.
#include <cstdint>
#include <vector>

#include "acyclic/core/types.hpp"

namespace acyclic {

/// Reusable scratch of findCandidates (no allocation once warm).
struct CandidateQueryData {
  struct Triangle {
    Vec3 a, b, c;     // in L
    Vec3 n;           // unit normal in L
    double nAbsSum;   // abs(n_x) + abs(n_y) + abs(n_z)
    Vec3 lo, hi;      // AABB in L
    Vec3 ea, eb, ec;  // inward edge normals n x (b - a), n x (c - b), n x (a - c): inside test
    Vec3 nW;          // the scene's outward normal of the triangle (W)
    int obstacle, triangle;
    /// -1 for a triangle. A large obstacle's BVH node (its index), standing for the usable
    /// triangles under it until the descent or the exact test needs them: lo/hi bound them
    /// (L), the other fields are unused (bounds: the AABB test only, planes: zero).
    int node = -1;
  };
  /// The elements of the query: triangles and BVH nodes (same index in bounds, planes and floatPlanes).
  std::vector<Triangle> triangles;
  /// The node test's data of triangles[i] in float (L): AABB centre and half sizes (rounded
  /// outwards), unit normal n, n.a and |n| per axis, and per edge its inward unit normal e in
  /// the plane, e.a for a vertex a of it and |e| per axis.
  struct NodeBound {
    float c[3], h[3], n[3], na, nAbs[3], pad0;
    float e[3][3], k[3], eAbs[3][3], pad1[3];
  };
  std::vector<NodeBound> bounds;
  /// Per triangle and child node, whether the node test keeps it (scratch of the traversal).
  std::vector<int> keep;
  /// The exact test's data of triangles[i]: unit normal n and inward unit edge normals
  /// ea, eb, ec with their offsets (n.a, ea.a, eb.b, ec.c), in L.
  struct Plane {
    double n[3], na, ea[3], ka, eb[3], kb, ec[3], kc;
  };
  std::vector<Plane> planes;
  /// planes[i] in float (n, n.a, ea, ka, eb, kb, ec, kc): the vectorised block filter.
  struct FloatPlane {
    float v[16];
  };
  std::vector<FloatPlane> floatPlanes;
  /// Bound of the float rounding error of the block filter's distances (m), set per query.
  double floatMargin = 0;
  /// Per-sample scratch of the block filter (a block's samples, padded).
  std::vector<float> best, second, bestInside, bestTriangle;
  std::vector<const FloatPlane*> blockPlanes;
  std::vector<int> active;  // per-depth lists of triangle indices, concatenated
  /// A block: samples [first, last) of one octree node and the triangles that may be within
  /// epsilon of it, blockTriangles[triBegin, triEnd).
  struct Block {
    int first, last, triBegin, triEnd;
    bool nodes;  ///< some of its elements are BVH nodes (exact test by branch and bound)
  };
  std::vector<Block> blocks;
  std::vector<int> blockTriangles;  // [0, blockTriangleCount) in use; grown, never shrunk
  int blockTriangleCount = 0;
  /// Triangles of one obstacle near the database's box (BVH query) and its stack.
  std::vector<int> nearTriangles, bvhStack;
  /// The query's frames and triangle filters, kept for the exact tests of node elements.
  struct Query {
    Iso3 X_LW;
    Vec3 limbRootW, up;
    Eigen::AlignedBox3d boxW, boxL;
    double minDot = -1;
    bool cone = false, facing = true;
  } query;
  /// Per obstacle, X_LO (rotation, translation) of the large ones (BVH nodes as elements).
  struct Frame {
    Mat3 R;
    Vec3 p;
  };
  std::vector<Frame> frames;
  int nodeElements = 0;  ///< BVH node elements created by the query
  /// Stack of the exact test's branch and bound in a node's subtree (evaluateCandidate reads
  /// the query's data as const; this is only its scratch).
  mutable std::vector<int> searchStack;
  /// The triangles that search meets near the minimum (with their plane distance, edge
  /// violation and lower bound, and element index or -1), scanned in scene order at its end.
  struct Met {
    Triangle T;
    Plane P;
    double dp, out, lb;
    int element;
  };
  mutable std::vector<Met> met;
};

}  // namespace acyclic
