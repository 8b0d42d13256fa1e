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
#include "acyclic/detail/candidate_query_data.hpp"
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

/// Reusable scratch of findCandidates (no allocation once warm): the caller owns one per thread,
/// as SceneQueryData. Its layout (float copies of the triangles and node bounds, per-block
/// lists) is the retrieval's internals: acyclic/detail/candidate_query_data.hpp.
struct CandidateQueryData;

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
