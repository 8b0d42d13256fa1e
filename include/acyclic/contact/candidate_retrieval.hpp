#pragma once
/// @file
/// Candidate retrieval of the paper's Section V-C: for a root placement and a limb, the samples
/// of the limb's database whose contact point (in world) lies within epsilon of an obstacle
/// surface usable by the limb, each with the nearest surface point, its triangle and normal.
///
/// Method: the scene's usable triangles near the database's bounds are moved into the
/// limb-root frame L; the database's linear octree (occupied nodes with the exact bounds of
/// their samples) is descended, keeping for each node only the triangles that may be within
/// epsilon of its samples' box (conservative float tests, vectorised over a node's children:
/// AABB gaps, plane slab and, near the blocks, the triangle's edge half-spaces); per block of
/// contiguous samples (Morton order), a vectorised float filter bounds each sample's distance to
/// the block's triangles and only chooses which exact double computation decides
/// (docs/contact-generation.md). The result equals a scan of all samples with the scene's
/// nearest-point query (within 1e-9 m, tested), without visiting the samples far from the scene.
/// Candidates come back compact (sample, nearest triangle); resolveCandidate gives the point.
#include <vector>

#include "acyclic/contact/limb_sample_database.hpp"
#include "acyclic/scene/scene.hpp"
#include "acyclic/scene/scene_query.hpp"

namespace acyclic {

struct CandidateRequest {
  double epsilon = 0.03;  ///< m: a sample qualifies when its contact point is within epsilon of a surface
  /// Usable obstacles (by default contact surfaces only: Obstacle::contact()).
  ObstacleFilter filter{true, {}};
  /// Usable triangles: world normal within surface.maxAngle (rad) of surface.up (the problem's
  /// per-limb surface filter; the default accepts every orientation).
  SurfaceFilter surface;
  /// Usable triangles face the limb: the limb root (origin of the database frame L) lies on
  /// the outer side of the triangle's plane. A triangle seen from behind (the underside of a
  /// floor, the far face of a block) can only be reached through its obstacle.
  bool facingLimbRoot = true;
  /// The traversal stops this many levels above the leaves: each node reached there is one
  /// block of 8^blockLevels voxels whose samples are tested exactly (fewer node tests, more
  /// sample tests as it grows; 2, blocks of 4 x 4 x 4 voxels, needs the fewest instructions
  /// on the benchmark scenes). The result does not depend on it.
  int blockLevels = 2;
  /// Obstacles of more triangles than this enter as BVH nodes refined near the samples
  /// (multi-resolution); the others triangle by triangle. The result does not depend on it.
  std::size_t nodeTriangles = 4096;
};

/// One candidate sample as retrieval returns it: the sample and its nearest usable triangle
/// (a CandidateQueryData::triangles index, which holds the obstacle, the scene triangle and the
/// normal). resolveCandidate gives the distance and the nearest surface point: the planner
/// needs them only for the few candidates it tries, and 8 bytes per candidate instead of 72
/// keep the result in the L1 cache.
struct CandidateRef {
  int sample = -1;
  int triangle = -1;  ///< index in CandidateQueryData::triangles
};

/// One candidate sample resolved (world frame).
struct Candidate {
  int sample = -1;
  double distance = 0;         ///< |contact point - nearest surface point| (m)
  Vec3 point = Vec3::Zero();   ///< nearest surface point (W)
  Vec3 normal = Vec3::Zero();  ///< outward unit normal of its triangle (W)
  int obstacle = -1;           ///< Scene index
  int triangle = -1;           ///< triangle of that obstacle
};

struct CandidateResult {
  std::vector<CandidateRef> candidates;  ///< sorted by sample index
  int trianglesConsidered = 0;           ///< usable triangles near the database's bounds
  int nodesVisited = 0;                  ///< octree nodes traversed
  int samplesTested = 0;                 ///< samples whose exact distance was computed
  int triangleTests = 0;                 ///< node-triangle and sample-triangle tests
  int exactTests = 0;                    ///< of which sample-triangle tests
  void clear() {
    candidates.clear();
    trianglesConsidered = nodesVisited = samplesTested = triangleTests = exactTests = 0;
  }
};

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

/// First phase of findCandidates: fills data.blocks (increasing sample ranges), a superset of
/// the candidates, each block with its triangles. Used by the contact generator to evaluate
/// candidates lazily in heuristic order.
void collectCandidateBlocks(const LimbSampleDatabase& database, const Scene& scene, const Iso3& X_WL,
                            const CandidateRequest& request, CandidateResult& result, CandidateQueryData& data);

/// Second phase: the exact test of sample `sample` of block `block` (after
/// collectCandidateBlocks with the same arguments). @return true and fills `out` when the
/// sample's contact point is within epsilon of one of the block's triangles.
bool evaluateCandidate(const LimbSampleDatabase& database, const Scene& scene, const Iso3& X_WL, double epsilon,
                       const CandidateQueryData& data, int block, int sample, Candidate& out);

/// Both phases over every block: all candidates, sorted by sample index.
/// @param X_WL placement of the limb-root frame in the world (LimbChain::X_WL()).
void findCandidates(const LimbSampleDatabase& database, const Scene& scene, const Iso3& X_WL,
                    const CandidateRequest& request, CandidateResult& result, CandidateQueryData& data);

/// The candidate `ref` of the last findCandidates with these arguments and `data`, resolved:
/// distance, nearest surface point and normal (W), obstacle and scene triangle (the values
/// evaluateCandidate gives for that sample, to the bit).
void resolveCandidate(const LimbSampleDatabase& database, const Iso3& X_WL, const CandidateQueryData& data,
                      const CandidateRef& ref, Candidate& out);

/// All candidates of `result` resolved (allocates: for tests and tools, not the hot path).
std::vector<Candidate> resolveCandidates(const LimbSampleDatabase& database, const Iso3& X_WL,
                                         const CandidateResult& result, const CandidateQueryData& data);

}  // namespace acyclic
