#include "acyclic/contact/candidate_retrieval.hpp"

#include <algorithm>
#include <cmath>

namespace acyclic {

namespace {

constexpr unsigned kTreeDepth = 16;
constexpr int kKeyOffset = 32768;  // octomap's tree_max_val for depth 16

struct Traversal {
  const octomap::OcTree& tree;
  const LimbSampleDatabase& db;
  double eps, res;
  CandidateQueryData& data;
  CandidateResult& result;
  unsigned levels;  // blocks are the nodes `levels` above the leaves
  int cursor = 0;   // voxel table position: leaves are met in increasing Morton order

  // Keeps the triangles of data.active[begin, end) that may be within eps of the node box.
  void visit(const octomap::OcTreeNode* node, unsigned depth, const unsigned k[3], std::size_t begin, std::size_t end) {
    ++result.nodesVisited;
    const double size = res * static_cast<double>(1u << (kTreeDepth - depth));
    const double h = 0.5 * size;
    Vec3 c;
    for (int a = 0; a < 3; ++a) c[a] = (static_cast<double>(static_cast<int>(k[a]) - kKeyOffset)) * res + h;
    const std::size_t mine = data.active.size();
    const double reach = h + eps;
    result.triangleTests += static_cast<int>(end - begin);
    for (std::size_t t = begin; t < end; ++t) {
      const int ti = data.active[t];
      const CandidateQueryData::Triangle& T = data.triangles[static_cast<std::size_t>(ti)];
      if (T.lo.x() > c.x() + reach || T.lo.y() > c.y() + reach || T.lo.z() > c.z() + reach ||
          T.hi.x() < c.x() - reach || T.hi.y() < c.y() - reach || T.hi.z() < c.z() - reach)
        continue;
      if (std::abs(T.n.dot(c - T.a)) > h * T.nAbsSum + eps) continue;
      data.active.push_back(ti);
    }
    const std::size_t mineEnd = data.active.size();
    if (mineEnd > mine) {
      if (depth == kTreeDepth - levels) {
        samples(k, mine, mineEnd);
      } else if (tree.nodeHasChildren(node)) {
        const unsigned half = 1u << (kTreeDepth - depth - 1);
        for (unsigned i = 0; i < 8; ++i) {
          if (!tree.nodeChildExists(node, i)) continue;
          const unsigned kc[3] = {k[0] + ((i & 1) ? half : 0), k[1] + ((i & 2) ? half : 0),
                                  k[2] + ((i & 4) ? half : 0)};
          visit(tree.getNodeChild(node, i), depth + 1, kc, mine, mineEnd);
        }
      }
    }
    data.active.resize(mine);
  }

  // Records the samples below the node of min key k (contiguous in Morton order) with the
  // node's triangles as one block.
  void samples(const unsigned k[3], std::size_t begin, std::size_t end) {
    const octomap::OcTreeKey key(static_cast<octomap::key_type>(k[0]), static_cast<octomap::key_type>(k[1]),
                                 static_cast<octomap::key_type>(k[2]));
    const std::uint64_t code = mortonCode(key);
    cursor = db.voxelFrom(code, cursor);
    const int v1 = db.voxelFrom(code + (std::uint64_t{1} << (3 * levels)), cursor);
    const int first = cursor < db.voxelCount() ? db.voxelStart(cursor) : db.size();
    const int last = v1 < db.voxelCount() ? db.voxelStart(v1) : db.size();
    cursor = v1;
    if (first >= last) return;
    CandidateQueryData::Block b;
    b.first = first;
    b.last = last;
    b.triBegin = static_cast<int>(data.blockTriangles.size());
    for (std::size_t t = begin; t < end; ++t) data.blockTriangles.push_back(data.active[t]);
    b.triEnd = static_cast<int>(data.blockTriangles.size());
    data.blocks.push_back(b);
  }
};

}  // namespace

void collectCandidateBlocks(const LimbSampleDatabase& db, const Scene& scene, const Iso3& X_WL,
                            const CandidateRequest& request, CandidateResult& result, CandidateQueryData& data) {
  result.clear();
  data.triangles.clear();
  data.active.clear();
  data.blocks.clear();
  data.blockTriangles.clear();
  if (db.size() == 0 || scene.empty()) return;
  const double eps = std::max(0.0, request.epsilon);
  // The database's bounds inflated by eps, in L and as a world AABB.
  Eigen::AlignedBox3d boxL = db.bounds();
  boxL.min().array() -= eps;
  boxL.max().array() += eps;
  Eigen::AlignedBox3d boxW;
  boxW.setEmpty();
  for (int i = 0; i < 8; ++i) boxW.extend(X_WL * boxL.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
  const Iso3 X_LW = X_WL.inverse();
  for (std::size_t o = 0; o < scene.size(); ++o) {
    const Obstacle& ob = scene.obstacle(o);
    if (!request.filter.accepts(ob) || !ob.bounds().intersects(boxW)) continue;
    const TriangleMesh& mesh = ob.worldMesh();
    const std::vector<Vec3>& normals = ob.worldNormals();
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      const Vec3i& tri = mesh.triangles[t];
      const Vec3& a = mesh.vertices[static_cast<std::size_t>(tri[0])];
      const Vec3& b = mesh.vertices[static_cast<std::size_t>(tri[1])];
      const Vec3& c = mesh.vertices[static_cast<std::size_t>(tri[2])];
      const Vec3 lo = a.cwiseMin(b).cwiseMin(c), hi = a.cwiseMax(b).cwiseMax(c);
      if ((lo.array() > boxW.max().array()).any() || (hi.array() < boxW.min().array()).any()) continue;
      CandidateQueryData::Triangle T;
      T.a = X_LW * a;
      T.b = X_LW * b;
      T.c = X_LW * c;
      T.n = X_LW.linear() * normals[t];
      T.lo = T.a.cwiseMin(T.b).cwiseMin(T.c);
      T.hi = T.a.cwiseMax(T.b).cwiseMax(T.c);
      if ((T.lo.array() > boxL.max().array()).any() || (T.hi.array() < boxL.min().array()).any()) continue;
      if (T.n.squaredNorm() < 0.5) continue;  // degenerate triangle: no surface, no normal
      T.n.normalize();
      T.nAbsSum = T.n.cwiseAbs().sum();
      T.ea = T.n.cross(T.b - T.a).normalized();
      T.eb = T.n.cross(T.c - T.b).normalized();
      T.ec = T.n.cross(T.a - T.c).normalized();
      if (T.ea.dot(T.c - T.a) < 0) {  // normal and winding disagree: flip the inside test
        T.ea = -T.ea;
        T.eb = -T.eb;
        T.ec = -T.ec;
      }
      T.obstacle = static_cast<int>(o);
      T.triangle = static_cast<int>(t);
      data.triangles.push_back(T);
    }
  }
  result.trianglesConsidered = static_cast<int>(data.triangles.size());
  if (data.triangles.empty()) return;
  const octomap::OcTree& tree = db.octree();
  const octomap::OcTreeNode* root = tree.getRoot();
  if (!root) return;
  for (std::size_t t = 0; t < data.triangles.size(); ++t) data.active.push_back(static_cast<int>(t));
  const unsigned levels = static_cast<unsigned>(std::min(8, std::max(0, request.blockLevels)));
  Traversal tr{tree, db, eps, db.resolution(), data, result, levels, 0};
  const unsigned k0[3] = {0, 0, 0};
  tr.visit(root, 0, k0, 0, data.active.size());
}

bool evaluateCandidate(const LimbSampleDatabase& db, const Scene& scene, const Iso3& X_WL, double epsilon,
                       const CandidateQueryData& data, int block, int sample, Candidate& out) {
  const CandidateQueryData::Block& B = data.blocks[static_cast<std::size_t>(block)];
  const Vec3 p = db.position(sample);
  const double eps = std::max(0.0, epsilon);
  double best = eps * eps;
  int bestT = -1;
  Vec3 bestPoint = Vec3::Zero();
  for (int t = B.triBegin; t < B.triEnd; ++t) {
    const int ti = data.blockTriangles[static_cast<std::size_t>(t)];
    const CandidateQueryData::Triangle& T = data.triangles[static_cast<std::size_t>(ti)];
    // The plane distance bounds the triangle distance from below; a point projecting inside
    // the triangle is at exactly that distance (the common case, no closest-point search).
    const double dp = T.n.dot(p - T.a);
    if (dp * dp > best) continue;
    // Signed distances to the edges' lines in the plane (unit inward edge normals): all >= 0
    // inside; otherwise the largest violation adds to a lower bound of the distance.
    const double sa = T.ea.dot(p - T.a), sb = T.eb.dot(p - T.b), sc = T.ec.dot(p - T.c);
    Vec3 x;
    if (sa >= 0 && sb >= 0 && sc >= 0) {
      x = p - dp * T.n;
    } else {
      const double out = std::min(std::min(sa, sb), sc);
      if (dp * dp + out * out > best) continue;
      x = closestPointOnTriangle(p, T.a, T.b, T.c);
    }
    const double d2 = (x - p).squaredNorm();
    // Triangles are in scene order: on a tie the first (lowest obstacle, triangle) wins.
    if (d2 < best || (d2 == best && bestT < 0)) {
      best = d2;
      bestT = ti;
      bestPoint = x;
    }
  }
  if (bestT < 0) return false;
  const CandidateQueryData::Triangle& T = data.triangles[static_cast<std::size_t>(bestT)];
  out.sample = sample;
  out.distance = std::sqrt(best);
  out.point = X_WL * bestPoint;
  out.obstacle = T.obstacle;
  out.triangle = T.triangle;
  out.normal =
      scene.obstacle(static_cast<std::size_t>(T.obstacle)).worldNormals()[static_cast<std::size_t>(T.triangle)];
  return true;
}

void findCandidates(const LimbSampleDatabase& db, const Scene& scene, const Iso3& X_WL, const CandidateRequest& request,
                    CandidateResult& result, CandidateQueryData& data) {
  collectCandidateBlocks(db, scene, X_WL, request, result, data);
  // Children are visited 0..7 and samples are stored in that (Morton) order: blocks, hence
  // the candidates, come out sorted by sample index.
  Candidate c;
  for (std::size_t b = 0; b < data.blocks.size(); ++b) {
    const CandidateQueryData::Block& B = data.blocks[b];
    result.samplesTested += B.last - B.first;
    result.triangleTests += (B.last - B.first) * (B.triEnd - B.triBegin);
    for (int i = B.first; i < B.last; ++i) {
      if (evaluateCandidate(db, scene, X_WL, request.epsilon, data, static_cast<int>(b), i, c))
        result.candidates.push_back(c);
    }
  }
}

}  // namespace acyclic
