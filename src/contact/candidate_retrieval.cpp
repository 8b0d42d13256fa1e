#include "acyclic/contact/candidate_retrieval.hpp"

#include <algorithm>
#include <cmath>

namespace acyclic {

// The vectorised filters are also compiled for x86-64-v3 (AVX2, FMA) and chosen at load time
// when the CPU has it (GCC function multi-versioning); the results do not depend on it (the
// float filters only choose between exact double computations, see findCandidates).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define ACYCLIC_VECTOR_CLONES __attribute__((target_clones("arch=x86-64-v3", "default")))
#else
#define ACYCLIC_VECTOR_CLONES
#endif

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
  int cursor = 0;   // cell (or voxel) table position: nodes are met in increasing Morton order

  // Keeps the triangles of data.active[begin, end) that may be within eps of the node box
  // (min key k, Morton code `code`); data.active[end, ...) is free scratch.
  void visit(const octomap::OcTreeNode* node, unsigned depth, const unsigned k[3], std::uint64_t code,
             std::size_t begin, std::size_t end) {
    ++result.nodesVisited;
    const unsigned blockDepth = kTreeDepth - levels;
    if (levels >= 1 && depth + 1 >= blockDepth) {
      cells(depth, code, begin, end);
      return;
    }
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
    if (depth == blockDepth) {
      voxel(code, end, out);  // levels == 0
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

  // Keeps the triangles in[0, n) that may be within eps of the box [lo, hi] (the node test on
  // the box of a node's samples instead of its cube) and writes them to out. @return how many.
  int boxFilter(const double lo[3], const double hi[3], const int* in, std::size_t n, int* out) {
    result.triangleTests += static_cast<int>(n);
    const double c0 = 0.5 * (lo[0] + hi[0]), c1 = 0.5 * (lo[1] + hi[1]), c2 = 0.5 * (lo[2] + hi[2]);
    const double h0 = 0.5 * (hi[0] - lo[0]), h1 = 0.5 * (hi[1] - lo[1]), h2 = 0.5 * (hi[2] - lo[2]);
    const double m = eps + kSlack;
    const double lo0 = lo[0] - m, lo1 = lo[1] - m, lo2 = lo[2] - m;
    const double hi0 = hi[0] + m, hi1 = hi[1] + m, hi2 = hi[2] + m;
    const CandidateQueryData::NodeBound* bounds = data.bounds.data();
    int kept = 0;
    for (std::size_t t = 0; t < n; ++t) {
      const int ti = in[t];
      const CandidateQueryData::NodeBound& B = bounds[ti];
      const double s = B.n[0] * c0 + B.n[1] * c1 + B.n[2] * c2 - B.na;
      const double r = B.nAbs[0] * h0 + B.nAbs[1] * h1 + B.nAbs[2] * h2;
      const bool keep = (B.lo[0] <= hi0) & (B.lo[1] <= hi1) & (B.lo[2] <= hi2) & (B.hi[0] >= lo0) & (B.hi[1] >= lo1) &
                        (B.hi[2] >= lo2) & (std::abs(s) <= r + m);
      out[kept] = ti;
      kept += keep ? 1 : 0;
    }
    return kept;
  }

  // Records the block of cells [c0, c1), whose samples' box is [lo, hi], with those of the
  // triangles in[0, n) that may be within eps of that box.
  void record(int c0, int c1, const double lo[3], const double hi[3], const int* in, std::size_t n) {
    const std::size_t base = data.blockTriangles.size();
    data.blockTriangles.resize(base + n);
    const int kept = boxFilter(lo, hi, in, n, data.blockTriangles.data() + base);
    data.blockTriangles.resize(base + static_cast<std::size_t>(kept));
    if (kept == 0) return;
    data.blocks.push_back({db.cellStart(c0), db.cellStart(c1), static_cast<int>(base), static_cast<int>(base) + kept});
  }

  // levels >= 1, a node at depth blockDepth - 1 (or blockDepth when the traversal starts
  // there) with the triangles data.active[begin, end): its cells (level-1 nodes, whose sample
  // boxes the database keeps) are contiguous in the cell table. The node's triangles are
  // filtered against the box of its samples (usually much smaller than its cube), then each
  // block (the cells sharing their code above the block level) against its own samples' box.
  void cells(unsigned depth, std::uint64_t code, std::size_t begin, std::size_t end) {
    const std::uint64_t span = std::uint64_t{1} << (3 * (kTreeDepth - depth));  // voxel codes below the node
    const int c0 = db.cellFrom(code >> 3, cursor);
    const int c1 = db.cellFrom((code + span) >> 3, c0);
    cursor = c1;
    if (c0 >= c1) return;
    // The node's blocks (at most 8) and their boxes.
    struct Group {
      int c0, c1;
      double lo[3], hi[3];
    } groups[8];
    int ng = 0;
    const unsigned shift = 3 * (levels - 1);  // cell code bits below the block level
    for (int c = c0; c < c1; ++ng) {
      Group& g = groups[ng];
      const std::uint64_t prefix = db.cellCode(c) >> shift;
      const double* box = db.cellBox(c);
      for (int a = 0; a < 3; ++a) {
        g.lo[a] = box[a];
        g.hi[a] = box[3 + a];
      }
      g.c0 = c;
      for (++c; c < c1 && (db.cellCode(c) >> shift) == prefix; ++c) {
        box = db.cellBox(c);
        for (int a = 0; a < 3; ++a) {
          g.lo[a] = box[a] < g.lo[a] ? box[a] : g.lo[a];
          g.hi[a] = box[3 + a] > g.hi[a] ? box[3 + a] : g.hi[a];
        }
      }
      g.c1 = c;
    }
    if (ng == 1) {  // one block (or the node is the block): no separate node test
      record(groups[0].c0, groups[0].c1, groups[0].lo, groups[0].hi, data.active.data() + begin, end - begin);
      return;
    }
    double lo[3], hi[3];
    for (int a = 0; a < 3; ++a) {
      lo[a] = groups[0].lo[a];
      hi[a] = groups[0].hi[a];
    }
    for (int i = 1; i < ng; ++i)
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], groups[i].lo[a]);
        hi[a] = std::max(hi[a], groups[i].hi[a]);
      }
    int* active = data.active.data();
    const std::size_t n = static_cast<std::size_t>(boxFilter(lo, hi, active + begin, end - begin, active + end));
    if (n == 0) return;
    for (int i = 0; i < ng; ++i) record(groups[i].c0, groups[i].c1, groups[i].lo, groups[i].hi, active + end, n);
  }

  // levels == 0: the samples of voxel `code` as one block, with those of the triangles
  // data.active[begin, end) that may be within eps of their box.
  void voxel(std::uint64_t code, std::size_t begin, std::size_t end) {
    cursor = db.voxelFrom(code, cursor);
    const int v1 = db.voxelFrom(code + 1, cursor);
    const int first = cursor < db.voxelCount() ? db.voxelStart(cursor) : db.size();
    const int last = v1 < db.voxelCount() ? db.voxelStart(v1) : db.size();
    cursor = v1;
    if (first >= last) return;
    double lo[3], hi[3];
    const double* p = db.positions();
    for (int a = 0; a < 3; ++a) lo[a] = hi[a] = p[3 * first + a];
    for (int i = first + 1; i < last; ++i)
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], p[3 * i + a]);
        hi[a] = std::max(hi[a], p[3 * i + a]);
      }
    const std::size_t n = end - begin;
    const std::size_t base = data.blockTriangles.size();
    data.blockTriangles.resize(base + n);
    const int kept = boxFilter(lo, hi, data.active.data() + begin, n, data.blockTriangles.data() + base);
    data.blockTriangles.resize(base + static_cast<std::size_t>(kept));
    if (kept == 0) return;
    data.blocks.push_back({first, last, static_cast<int>(base), static_cast<int>(base) + kept});
  }
};

}  // namespace

void collectCandidateBlocks(const LimbSampleDatabase& db, const Scene& scene, const Iso3& X_WL,
                            const CandidateRequest& request, CandidateResult& result, CandidateQueryData& data) {
  result.clear();
  data.triangles.clear();
  data.bounds.clear();
  data.planes.clear();
  data.floatPlanes.clear();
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
  double offsets = 0;  // largest plane / edge offset of the kept triangles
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
      T.nW = normals[t];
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
      for (int a = 0; a < 3; ++a) B.nAbs[a] = std::abs(T.n[a]);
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
      CandidateQueryData::FloatPlane F;
      const double values[16] = {P.n[0],  P.n[1],  P.n[2],  P.na, P.ea[0], P.ea[1], P.ea[2], P.ka,
                                 P.eb[0], P.eb[1], P.eb[2], P.kb, P.ec[0], P.ec[1], P.ec[2], P.kc};
      for (int i = 0; i < 16; ++i) F.v[i] = static_cast<float>(values[i]);
      data.floatPlanes.push_back(F);
      offsets = std::max({offsets, std::abs(P.na), std::abs(P.ka), std::abs(P.kb), std::abs(P.kc)});
    }
  }
  result.trianglesConsidered = static_cast<int>(data.triangles.size());
  if (data.triangles.empty()) return;
  // The block filter's float distances n.p - k (|n| = 1) err by less than about 8 float
  // epsilons (6e-8) times |p|_1 + |k| (rounding of p, n and k, three products and sums, the
  // subtraction); floatMargin is 8 times that bound, so its decisions are those of exact
  // arithmetic (docs/contact-generation.md).
  const Vec3 extent = db.bounds().min().cwiseAbs().cwiseMax(db.bounds().max().cwiseAbs());
  data.floatMargin = 1e-6 + 4e-6 * (extent.sum() + offsets);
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
  out.normal = T.nW;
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

namespace {

// The block filter: for the samples (x, y, z)[0, n) (n a multiple of 8) and the float planes
// of a block's triangles planes[0, count), per sample the smallest and the second smallest
// lower bound of the squared distance over the triangles (plane distance squared plus the
// squared violation of the most violated edge: exact when the point projects inside), the
// local index of the smallest (as a float: selects of one width, which GCC vectorises) and
// its smallest edge distance (> 0: projects inside). Branch-free: the selects go to
// temporaries, then plain stores (conditional stores are not vectorised).
ACYCLIC_VECTOR_CLONES void blockFilter(const float* __restrict x, const float* __restrict y, const float* __restrict z,
                                       int n, const CandidateQueryData::FloatPlane* const* planes, int count,
                                       float* __restrict best, float* __restrict second, float* __restrict inside,
                                       float* __restrict which) {
  for (int j = 0; j < n; ++j) {  // n is a multiple of 8
    best[j] = HUGE_VALF;
    second[j] = HUGE_VALF;
    inside[j] = -HUGE_VALF;
    which[j] = 0;
  }
  for (int t = 0; t < count; ++t) {
    const float* P = planes[t]->v;
    const float n0 = P[0], n1 = P[1], n2 = P[2], na = P[3];
    const float a0 = P[4], a1 = P[5], a2 = P[6], ka = P[7];
    const float b0 = P[8], b1 = P[9], b2 = P[10], kb = P[11];
    const float c0 = P[12], c1 = P[13], c2 = P[14], kc = P[15];
    const float tf = static_cast<float>(t);
    for (int j0 = 0; j0 < n; j0 += 8) {
      for (int j = j0; j < j0 + 8; ++j) {  // fixed trip count: whole vectors, no epilogue
        const float px = x[j], py = y[j], pz = z[j];
        const float dp = n0 * px + n1 * py + n2 * pz - na;
        const float sa = a0 * px + a1 * py + a2 * pz - ka;
        const float sb = b0 * px + b1 * py + b2 * pz - kb;
        const float sc = c0 * px + c1 * py + c2 * pz - kc;
        const float mab = sb < sa ? sb : sa;
        const float m = sc < mab ? sc : mab;
        const float o = 0.5f * (m - std::fabs(m));  // min(m, 0), exactly
        const float lb = dp * dp + o * o;
        const float b = best[j], s = second[j], in = inside[j], w = which[j];
        const bool better = lb < b;
        const float sl = lb < s ? lb : s;
        const float ns = better ? b : sl;
        const float ni = better ? m : in;
        const float nw = better ? tf : w;
        const float nb = better ? lb : b;
        second[j] = ns;
        inside[j] = ni;
        which[j] = nw;
        best[j] = nb;
      }
    }
  }
}

}  // namespace

void findCandidates(const LimbSampleDatabase& db, const Scene& scene, const Iso3& X_WL, const CandidateRequest& request,
                    CandidateResult& result, CandidateQueryData& data) {
  collectCandidateBlocks(db, scene, X_WL, request, result, data);
  // Children are visited 0..7 and samples are stored in that (Morton) order: blocks, hence
  // the candidates, come out sorted by sample index.
  const double eps = std::max(0.0, request.epsilon);
  const double eps2 = eps * eps;
  const double margin = data.floatMargin;
  const float reject = static_cast<float>((eps + 2 * margin) * (eps + 2 * margin));
  const double* pos = db.positions();
  for (std::size_t b = 0; b < data.blocks.size(); ++b) {
    const CandidateQueryData::Block& B = data.blocks[b];
    const int nt = B.triEnd - B.triBegin;
    const int n = B.last - B.first;
    result.samplesTested += n;
    result.triangleTests += n * nt;
    result.exactTests += n * nt;
    const int* tris = data.blockTriangles.data() + B.triBegin;
    const int n8 = (n + 7) & ~7;  // the float arrays are padded past the last sample
    if (static_cast<int>(data.best.size()) < n8) {
      data.best.resize(static_cast<std::size_t>(n8));
      data.second.resize(static_cast<std::size_t>(n8));
      data.bestInside.resize(static_cast<std::size_t>(n8));
      data.bestTriangle.resize(static_cast<std::size_t>(n8));
    }
    if (data.blockPlanes.size() < static_cast<std::size_t>(nt)) data.blockPlanes.resize(static_cast<std::size_t>(nt));
    for (int t = 0; t < nt; ++t)
      data.blockPlanes[static_cast<std::size_t>(t)] = &data.floatPlanes[static_cast<std::size_t>(tris[t])];
    blockFilter(db.xs() + B.first, db.ys() + B.first, db.zs() + B.first, n8, data.blockPlanes.data(), nt,
                data.best.data(), data.second.data(), data.bestInside.data(), data.bestTriangle.data());
    for (int j = 0; j < n; ++j) {
      const std::size_t sj = static_cast<std::size_t>(j);
      // Farther than eps from every triangle, float rounding included.
      if (data.best[sj] > reject) continue;
      const int i = B.first + j;
      const Vec3 p(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);
      double best = eps2;
      int bestT = -1;
      Vec3 bestPoint;
      const double lead = std::sqrt(static_cast<double>(data.best[sj])) + 4 * margin;
      if (data.bestInside[sj] >= 2 * margin && static_cast<double>(data.second[sj]) > lead * lead) {
        // The point projects inside its best triangle and every other one is farther by
        // more than the float error: that triangle is the nearest, at its plane distance,
        // computed as the exact scan's inside case computes it (same bits).
        const int ti = tris[static_cast<int>(data.bestTriangle[sj])];
        const CandidateQueryData::Plane& P = data.planes[static_cast<std::size_t>(ti)];
        const double dp = dot3(P.n, p) - P.na;
        if (dp * dp > eps2) continue;
        const Vec3 x = p - dp * Vec3(P.n[0], P.n[1], P.n[2]);
        const double d2 = (x - p).squaredNorm();
        if (d2 > eps2) continue;
        best = d2;
        bestT = ti;
        bestPoint = x;
      } else if (!nearestTriangle(data, tris, nt, p, best, bestT, bestPoint)) {
        continue;  // the exact scan of the block's triangles
      }
      result.candidates.emplace_back();
      fillCandidate(scene, X_WL, data, i, best, bestT, bestPoint, result.candidates.back());
    }
  }
}

}  // namespace acyclic
