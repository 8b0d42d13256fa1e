#include "acyclic/contact/candidate_retrieval.hpp"

#include <algorithm>
#include <cmath>

namespace acyclic {

namespace {

constexpr unsigned kTreeDepth = 16;
constexpr int kKeyOffset = 32768;  // octomap's tree_max_val for depth 16
// Margin (m) of the conservative node tests, so that their rounding never drops a triangle
// that the exact test would accept.
constexpr double kSlack = 1e-9;

struct Traversal {
  const octomap::OcTree& tree;
  const LimbSampleDatabase& db;
  double eps, res;
  CandidateQueryData& data;
  CandidateResult& result;
  unsigned levels;  // blocks are the nodes `levels` above the leaves
  int cursor = 0;   // voxel table position: leaves are met in increasing Morton order

  // Keeps the triangles of data.active[begin, end) that may be within eps of the node box
  // (min key k, Morton code `code`); data.active[end, ...) is free scratch.
  void visit(const octomap::OcTreeNode* node, unsigned depth, const unsigned k[3], std::uint64_t code,
             std::size_t begin, std::size_t end) {
    ++result.nodesVisited;
    const double size = res * static_cast<double>(1u << (kTreeDepth - depth));
    const double h = 0.5 * size;
    double c[3];
    for (int a = 0; a < 3; ++a) c[a] = (static_cast<double>(static_cast<int>(k[a]) - kKeyOffset)) * res + h;
    const double reach = h + eps + kSlack;
    result.triangleTests += static_cast<int>(end - begin);
    const double lo0 = c[0] - reach, lo1 = c[1] - reach, lo2 = c[2] - reach;
    const double hi0 = c[0] + reach, hi1 = c[1] + reach, hi2 = c[2] + reach;
    const double slab = eps + kSlack;
    const CandidateQueryData::NodeBound* bounds = data.bounds.data();
    int* active = data.active.data();
    // Branch-free filter: every index is written, the cursor only advances for kept ones.
    std::size_t out = end;
    for (std::size_t t = begin; t < end; ++t) {
      const int ti = active[t];
      const CandidateQueryData::NodeBound& B = bounds[ti];
      const double s = B.n[0] * c[0] + B.n[1] * c[1] + B.n[2] * c[2] - B.na;
      const bool keep = (B.lo[0] <= hi0) & (B.lo[1] <= hi1) & (B.lo[2] <= hi2) & (B.hi[0] >= lo0) & (B.hi[1] >= lo1) &
                        (B.hi[2] >= lo2) & (std::abs(s) <= h * B.nAbsSum + slab);
      active[out] = ti;
      out += keep ? 1 : 0;
    }
    if (out == end) return;
    if (depth == kTreeDepth - levels) {
      samples(code, end, out);
    } else if (tree.nodeHasChildren(node)) {
      const unsigned half = 1u << (kTreeDepth - depth - 1);
      const unsigned shift = 3 * (kTreeDepth - depth - 1);
      for (unsigned i = 0; i < 8; ++i) {
        if (!tree.nodeChildExists(node, i)) continue;
        const unsigned kc[3] = {k[0] + ((i & 1) ? half : 0), k[1] + ((i & 2) ? half : 0), k[2] + ((i & 4) ? half : 0)};
        visit(tree.getNodeChild(node, i), depth + 1, kc, code | (std::uint64_t{i} << shift), end, out);
      }
    }
  }

  // Records the samples below the node of Morton code `code` (contiguous in Morton order)
  // with the node's triangles as one block.
  void samples(std::uint64_t code, std::size_t begin, std::size_t end) {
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
    // The node's triangles again against the box of the block's own samples (usually much
    // smaller than the node): the same conservative test, fewer exact tests.
    Vec3 lo = db.position(first), hi = lo;
    for (int i = first + 1; i < last; ++i) {
      const Vec3 p = db.position(i);
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    const Vec3 c = 0.5 * (lo + hi), hb = 0.5 * (hi - lo);
    const double m = eps + kSlack;
    const double lo0 = lo.x() - m, lo1 = lo.y() - m, lo2 = lo.z() - m;
    const double hi0 = hi.x() + m, hi1 = hi.y() + m, hi2 = hi.z() + m;
    const CandidateQueryData::NodeBound* bounds = data.bounds.data();
    for (std::size_t t = begin; t < end; ++t) {
      const int ti = data.active[t];
      const CandidateQueryData::NodeBound& B = bounds[ti];
      const double s = B.n[0] * c.x() + B.n[1] * c.y() + B.n[2] * c.z() - B.na;
      const double r = std::abs(B.n[0]) * hb.x() + std::abs(B.n[1]) * hb.y() + std::abs(B.n[2]) * hb.z();
      const bool keep = (B.lo[0] <= hi0) & (B.lo[1] <= hi1) & (B.lo[2] <= hi2) & (B.hi[0] >= lo0) & (B.hi[1] >= lo1) &
                        (B.hi[2] >= lo2) & (std::abs(s) <= r + m);
      if (keep) data.blockTriangles.push_back(ti);
    }
    b.triEnd = static_cast<int>(data.blockTriangles.size());
    if (b.triEnd == b.triBegin) return;
    data.blocks.push_back(b);
  }
};

}  // namespace

void collectCandidateBlocks(const LimbSampleDatabase& db, const Scene& scene, const Iso3& X_WL,
                            const CandidateRequest& request, CandidateResult& result, CandidateQueryData& data) {
  result.clear();
  data.triangles.clear();
  data.bounds.clear();
  data.planes.clear();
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
  const bool coneFilter = request.maxNormalAngle < M_PI;
  const double minDot = std::cos(request.maxNormalAngle);
  const Vec3 up = request.normalDirection.normalized();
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
      if (coneFilter && !(normals[t].dot(up) >= minDot)) continue;
      if (request.facingLimbRoot && !(normals[t].dot(X_WL.translation() - a) > 0)) continue;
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
      CandidateQueryData::NodeBound B;
      for (int a = 0; a < 3; ++a) {
        B.lo[a] = T.lo[a];
        B.hi[a] = T.hi[a];
        B.n[a] = T.n[a];
      }
      B.na = T.n.dot(T.a);
      B.nAbsSum = T.nAbsSum;
      data.bounds.push_back(B);
      CandidateQueryData::Plane P;
      for (int a = 0; a < 3; ++a) {
        P.n[a] = T.n[a];
        P.ea[a] = T.ea[a];
        P.eb[a] = T.eb[a];
        P.ec[a] = T.ec[a];
      }
      P.na = T.n.dot(T.a);
      P.ka = T.ea.dot(T.a);
      P.kb = T.eb.dot(T.b);
      P.kc = T.ec.dot(T.c);
      data.planes.push_back(P);
    }
  }
  result.trianglesConsidered = static_cast<int>(data.triangles.size());
  if (data.triangles.empty()) return;
  const octomap::OcTree& tree = db.octree();
  const octomap::OcTreeNode* root = tree.getRoot();
  if (!root) return;
  // Per-depth lists, each at most all the triangles: room for the whole descent.
  const std::size_t nt = data.triangles.size();
  data.active.resize(nt * (kTreeDepth + 2));
  for (std::size_t t = 0; t < nt; ++t) data.active[t] = static_cast<int>(t);
  const unsigned levels = static_cast<unsigned>(std::min(8, std::max(0, request.blockLevels)));
  Traversal tr{tree, db, eps, db.resolution(), data, result, levels, 0};
  // Start at the deepest level where the samples' bounds span at most 2 nodes per axis: the
  // nodes above are huge (the root is kilometres wide) and would keep every triangle.
  octomap::OcTreeKey kLo, kHi;
  if (!tree.coordToKeyChecked(
          octomap::point3d(static_cast<float>(db.bounds().min().x()), static_cast<float>(db.bounds().min().y()),
                           static_cast<float>(db.bounds().min().z())),
          kLo) ||
      !tree.coordToKeyChecked(
          octomap::point3d(static_cast<float>(db.bounds().max().x()), static_cast<float>(db.bounds().max().y()),
                           static_cast<float>(db.bounds().max().z())),
          kHi)) {
    const unsigned k0[3] = {0, 0, 0};
    tr.visit(root, 0, k0, 0, 0, nt);
    return;
  }
  unsigned depth = kTreeDepth - levels;
  auto spans = [&](unsigned d) {
    const unsigned shift = kTreeDepth - d;
    for (int a = 0; a < 3; ++a)
      if ((static_cast<unsigned>(kHi[a]) >> shift) - (static_cast<unsigned>(kLo[a]) >> shift) > 1) return false;
    return true;
  };
  while (depth > 0 && !spans(depth)) --depth;
  if (depth == 0) {  // octomap's search reads depth 0 as "the leaves"
    const unsigned k0[3] = {0, 0, 0};
    tr.visit(root, 0, k0, 0, 0, nt);
    return;
  }
  // float rounding of coordToKey may miss a sample by a voxel: widen the range by one key.
  const unsigned shift = kTreeDepth - depth;
  struct Start {
    std::uint64_t code;
    unsigned k[3];
    const octomap::OcTreeNode* node;
  };
  Start starts[27];
  int ns = 0;
  unsigned lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = (std::max(1u, static_cast<unsigned>(kLo[a])) - 1) >> shift;
    hi[a] = (std::min(65534u, static_cast<unsigned>(kHi[a])) + 1) >> shift;
  }
  for (unsigned x = lo[0]; x <= hi[0]; ++x)
    for (unsigned y = lo[1]; y <= hi[1]; ++y)
      for (unsigned z = lo[2]; z <= hi[2]; ++z) {
        Start st;
        st.k[0] = x << shift;
        st.k[1] = y << shift;
        st.k[2] = z << shift;
        const octomap::OcTreeKey key(static_cast<octomap::key_type>(st.k[0]), static_cast<octomap::key_type>(st.k[1]),
                                     static_cast<octomap::key_type>(st.k[2]));
        st.node = tree.search(key, depth);
        if (!st.node) continue;
        st.code = mortonCode(key);
        starts[ns++] = st;
      }
  std::sort(starts, starts + ns, [](const Start& a, const Start& b) { return a.code < b.code; });
  for (int i = 0; i < ns; ++i) tr.visit(starts[i].node, depth, starts[i].k, starts[i].code, 0, nt);
}

namespace {

inline double dot3(const double* u, const Vec3& p) { return u[0] * p.x() + u[1] * p.y() + u[2] * p.z(); }

// Nearest of the triangles tris[0, count) to p within sqrt(best): updates best (squared
// distance), bestT and bestPoint (L). @return whether one was found.
inline bool nearestTriangle(const CandidateQueryData& data, const int* tris, int count, const Vec3& p, double& best,
                            int& bestT, Vec3& bestPoint) {
  const CandidateQueryData::Plane* planes = data.planes.data();
  bool found = false;
  for (int t = 0; t < count; ++t) {
    const int ti = tris[t];
    const CandidateQueryData::Plane& P = planes[ti];
    // The plane distance bounds the triangle distance from below; a point projecting inside
    // the triangle is at exactly that distance (the common case, no closest-point search).
    const double dp = dot3(P.n, p) - P.na;
    if (dp * dp > best) continue;
    // Signed distances to the edges' lines in the plane (unit inward edge normals): all >= 0
    // inside; otherwise the largest violation adds to a lower bound of the distance.
    const double sa = dot3(P.ea, p) - P.ka, sb = dot3(P.eb, p) - P.kb, sc = dot3(P.ec, p) - P.kc;
    const double out = std::min(std::min(sa, sb), std::min(sc, 0.0));
    if (dp * dp + out * out > best) continue;
    Vec3 x;
    if (out >= 0) {
      x = p - dp * Vec3(P.n[0], P.n[1], P.n[2]);
    } else {
      const CandidateQueryData::Triangle& T = data.triangles[static_cast<std::size_t>(ti)];
      x = closestPointOnTriangle(p, T.a, T.b, T.c);
    }
    const double d2 = (x - p).squaredNorm();
    // Triangles are in scene order: on a tie the first (lowest obstacle, triangle) wins.
    if (d2 < best || (d2 == best && !found && bestT < 0)) {
      best = d2;
      bestT = ti;
      bestPoint = x;
      found = true;
    }
  }
  return found;
}

void fillCandidate(const Scene& scene, const Iso3& X_WL, const CandidateQueryData& data, int sample, double best,
                   int bestT, const Vec3& bestPoint, Candidate& out) {
  const CandidateQueryData::Triangle& T = data.triangles[static_cast<std::size_t>(bestT)];
  out.sample = sample;
  out.distance = std::sqrt(best);
  out.point = X_WL * bestPoint;
  out.obstacle = T.obstacle;
  out.triangle = T.triangle;
  out.normal =
      scene.obstacle(static_cast<std::size_t>(T.obstacle)).worldNormals()[static_cast<std::size_t>(T.triangle)];
}

}  // namespace

bool evaluateCandidate(const LimbSampleDatabase& db, const Scene& scene, const Iso3& X_WL, double epsilon,
                       const CandidateQueryData& data, int block, int sample, Candidate& out) {
  const CandidateQueryData::Block& B = data.blocks[static_cast<std::size_t>(block)];
  const double eps = std::max(0.0, epsilon);
  double best = eps * eps;
  int bestT = -1;
  Vec3 bestPoint;
  if (!nearestTriangle(data, data.blockTriangles.data() + B.triBegin, B.triEnd - B.triBegin, db.position(sample), best,
                       bestT, bestPoint))
    return false;
  fillCandidate(scene, X_WL, data, sample, best, bestT, bestPoint, out);
  return true;
}

void findCandidates(const LimbSampleDatabase& db, const Scene& scene, const Iso3& X_WL, const CandidateRequest& request,
                    CandidateResult& result, CandidateQueryData& data) {
  collectCandidateBlocks(db, scene, X_WL, request, result, data);
  // Children are visited 0..7 and samples are stored in that (Morton) order: blocks, hence
  // the candidates, come out sorted by sample index.
  const double eps = std::max(0.0, request.epsilon);
  Candidate c;
  for (std::size_t b = 0; b < data.blocks.size(); ++b) {
    const CandidateQueryData::Block& B = data.blocks[b];
    const int nt = B.triEnd - B.triBegin;
    result.samplesTested += B.last - B.first;
    result.triangleTests += (B.last - B.first) * nt;
    result.exactTests += (B.last - B.first) * nt;
    const int* tris = data.blockTriangles.data() + B.triBegin;
    for (int i = B.first; i < B.last; ++i) {
      double best = eps * eps;
      int bestT = -1;
      Vec3 bestPoint;
      if (!nearestTriangle(data, tris, nt, db.position(i), best, bestT, bestPoint)) continue;
      fillCandidate(scene, X_WL, data, i, best, bestT, bestPoint, c);
      result.candidates.push_back(c);
    }
  }
}

}  // namespace acyclic
