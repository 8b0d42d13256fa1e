#include "acyclic/contact/candidate_retrieval.hpp"

#include "scene/obstacle_bvh.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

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

// Margin (m) of the conservative node tests, so that their rounding never drops a triangle
// that the exact test would accept.
constexpr double kSlack = 1e-9;

// The node tests of a node's children: keep[8 i + j] = 1 when triangle list[i] may be within
// `reach` of the float box j of (c, h) (the arrays start at the first child; lanes past the
// last child are computed and ignored): every AABB gap |c_t - c| - (h_t + h) and the plane's
// slab excess |n.c - n.a| - |n|.h is <= reach.
template <bool kEdges>
inline __attribute__((always_inline)) void childTestsT(const float* __restrict cx, const float* __restrict cy,
                                                       const float* __restrict cz, const float* __restrict hx,
                                                       const float* __restrict hy, const float* __restrict hz,
                                                       const CandidateQueryData::NodeBound* bounds, const int* list,
                                                       int n, float reach, int* __restrict keep) {
  for (int i = 0; i < n; ++i) {
    const CandidateQueryData::NodeBound& B = bounds[list[i]];
    const float tcx = B.c[0], tcy = B.c[1], tcz = B.c[2], thx = B.h[0], thy = B.h[1], thz = B.h[2];
    const float n0 = B.n[0], n1 = B.n[1], n2 = B.n[2], na = B.na, a0 = B.nAbs[0], a1 = B.nAbs[1], a2 = B.nAbs[2];
    const float(&e)[3][3] = B.e;
    const float(&ea)[3][3] = B.eAbs;
    for (int j = 0; j < 8; ++j) {
      const float gx = std::fabs(tcx - cx[j]) - (thx + hx[j]);
      const float gy = std::fabs(tcy - cy[j]) - (thy + hy[j]);
      const float gz = std::fabs(tcz - cz[j]) - (thz + hz[j]);
      const float gs = std::fabs(n0 * cx[j] + n1 * cy[j] + n2 * cz[j] - na) - (a0 * hx[j] + a1 * hy[j] + a2 * hz[j]);
      // Edge half-spaces (the triangle lies on the inner side of each): the box's farthest
      // reach inwards, e.c + |e|.h, falls short of e.a by the gap.
      const float g0 = B.k[0] - (e[0][0] * cx[j] + e[0][1] * cy[j] + e[0][2] * cz[j]) -
                       (ea[0][0] * hx[j] + ea[0][1] * hy[j] + ea[0][2] * hz[j]);
      const float g1 = B.k[1] - (e[1][0] * cx[j] + e[1][1] * cy[j] + e[1][2] * cz[j]) -
                       (ea[1][0] * hx[j] + ea[1][1] * hy[j] + ea[1][2] * hz[j]);
      const float g2 = B.k[2] - (e[2][0] * cx[j] + e[2][1] * cy[j] + e[2][2] * cz[j]) -
                       (ea[2][0] * hx[j] + ea[2][1] * hy[j] + ea[2][2] * hz[j]);
      const float gxy = gx > gy ? gx : gy;
      const float gzs = gz > gs ? gz : gs;
      const float g01 = g0 > g1 ? g0 : g1;
      const float g2a = g2 > gxy ? g2 : gxy;
      const float g = (gzs > g01 ? gzs : g01) > g2a ? (gzs > g01 ? gzs : g01) : g2a;
      const float gb = gxy > gzs ? gxy : gzs;
      keep[8 * i + j] = (kEdges ? g : gb) <= reach ? 1 : 0;
    }
  }
}

// The edge half-spaces prune near the blocks (whose boxes are small next to a triangle); above,
// the AABB and slab tests do nearly all the pruning at half the cost.
ACYCLIC_VECTOR_CLONES void childTests(bool edges, const float* __restrict cx, const float* __restrict cy,
                                      const float* __restrict cz, const float* __restrict hx,
                                      const float* __restrict hy, const float* __restrict hz,
                                      const CandidateQueryData::NodeBound* bounds, const int* list, int n, float reach,
                                      int* __restrict keep) {
  if (edges)
    childTestsT<true>(cx, cy, cz, hx, hy, hz, bounds, list, n, reach, keep);
  else
    childTestsT<false>(cx, cy, cz, hx, hy, hz, bounds, list, n, reach, keep);
}

// The box in L of a BVH node (its OBB in the obstacle frame O moved by X_LO), widened by a
// rounding slack: it contains every triangle under the node.
inline void nodeBox(const Mat3& axis, const Vec3& centre, const Vec3& extent, const CandidateQueryData::Frame& X_LO,
                    Vec3& c, Vec3& h) {
  c = X_LO.R * centre + X_LO.p;
  h = (X_LO.R * axis).cwiseAbs() * extent;
  h.array() += 1e-9 * (1 + c.cwiseAbs().maxCoeff() + h.maxCoeff());
}

// Triangle t of obstacle o (scene index) prepared for the query (in L) under its filters: world
// AABB in the query's world box, normal in the cone, facing the limb root, AABB in L in the
// database's box, not degenerate. One function for every caller: the same bits everywhere.
bool prepareTriangle(const CandidateQueryData::Query& q, const Obstacle& ob, int o, std::size_t t,
                     CandidateQueryData::Triangle& T, CandidateQueryData::Plane& P) {
  const TriangleMesh& mesh = ob.worldMesh();
  const Vec3& nW = ob.worldNormals()[t];
  const Vec3i& tri = mesh.triangles[t];
  const Vec3& a = mesh.vertices[static_cast<std::size_t>(tri[0])];
  const Vec3& b = mesh.vertices[static_cast<std::size_t>(tri[1])];
  const Vec3& c = mesh.vertices[static_cast<std::size_t>(tri[2])];
  const Vec3 lo = a.cwiseMin(b).cwiseMin(c), hi = a.cwiseMax(b).cwiseMax(c);
  if ((lo.array() > q.boxW.max().array()).any() || (hi.array() < q.boxW.min().array()).any()) return false;
  if (q.cone && !(nW.dot(q.up) >= q.minDot)) return false;
  if (q.facing && !(nW.dot(q.limbRootW - a) > 0)) return false;
  T.a = q.X_LW * a;
  T.b = q.X_LW * b;
  T.c = q.X_LW * c;
  T.n = q.X_LW.linear() * nW;
  T.lo = T.a.cwiseMin(T.b).cwiseMin(T.c);
  T.hi = T.a.cwiseMax(T.b).cwiseMax(T.c);
  if ((T.lo.array() > q.boxL.max().array()).any() || (T.hi.array() < q.boxL.min().array()).any()) return false;
  if (T.n.squaredNorm() < 0.5) return false;  // degenerate triangle: no surface, no normal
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
  T.nW = nW;
  T.obstacle = o;
  T.triangle = static_cast<int>(t);
  T.node = -1;
  for (int k = 0; k < 3; ++k) {
    P.n[k] = T.n[k];
    P.ea[k] = T.ea[k];
    P.eb[k] = T.eb[k];
    P.ec[k] = T.ec[k];
  }
  P.na = T.n.dot(T.a);
  P.ka = T.ea.dot(T.a);
  P.kb = T.eb.dot(T.b);
  P.kc = T.ec.dot(T.c);
  return true;
}

// The float box (centre, half sizes rounded up, covering the centre's rounding) of [lo, hi].
inline void floatBox(const Vec3& lo, const Vec3& hi, CandidateQueryData::NodeBound& B) {
  for (int a = 0; a < 3; ++a) {
    const double c = 0.5 * (lo[a] + hi[a]);
    B.c[a] = static_cast<float>(c);
    const double need = std::max(hi[a] - static_cast<double>(B.c[a]), static_cast<double>(B.c[a]) - lo[a]);
    // Rounded up: the nearest float errs by at most 2^-24 relative, the factor adds 2^-22.
    B.h[a] = static_cast<float>(need * (1 + 0x1p-22));
  }
}

// Appends a prepared triangle to the query's elements. @return its index.
int addTriangle(CandidateQueryData& data, const CandidateQueryData::Triangle& T, const CandidateQueryData::Plane& P) {
  data.triangles.push_back(T);
  CandidateQueryData::NodeBound B;
  floatBox(T.lo, T.hi, B);
  for (int a = 0; a < 3; ++a) {
    B.n[a] = static_cast<float>(T.n[a]);
    B.nAbs[a] = std::abs(B.n[a]);
  }
  B.na = static_cast<float>(P.na);
  B.pad0 = 0;
  const Vec3* edges[3] = {&T.ea, &T.eb, &T.ec};
  const double offsets[3] = {P.ka, P.kb, P.kc};
  for (int k = 0; k < 3; ++k) {
    for (int a = 0; a < 3; ++a) {
      B.e[k][a] = static_cast<float>((*edges[k])[a]);
      B.eAbs[k][a] = std::abs(B.e[k][a]);
    }
    B.k[k] = static_cast<float>(offsets[k]);
    B.pad1[k] = 0;
  }
  data.bounds.push_back(B);
  data.planes.push_back(P);
  CandidateQueryData::FloatPlane F;
  const double values[16] = {P.n[0],  P.n[1],  P.n[2],  P.na, P.ea[0], P.ea[1], P.ea[2], P.ka,
                             P.eb[0], P.eb[1], P.eb[2], P.kb, P.ec[0], P.ec[1], P.ec[2], P.kc};
  for (int i = 0; i < 16; ++i) F.v[i] = static_cast<float>(values[i]);
  data.floatPlanes.push_back(F);
  return static_cast<int>(data.triangles.size() - 1);
}

// Appends BVH node `node` of obstacle o, of box (c, h) in L, as an element: the node tests see
// only its AABB (no plane: zero normal, no edge: offsets far below any reach).
int addNode(CandidateQueryData& data, int o, int node, const Vec3& c, const Vec3& h) {
  // Only the fields a node uses are set (the triangle's are never read for a node).
  CandidateQueryData::Triangle& T = data.triangles.emplace_back();
  T.obstacle = o;
  T.triangle = -1;
  T.node = node;
  T.lo = c - h;
  T.hi = c + h;
  CandidateQueryData::NodeBound& B = data.bounds.emplace_back();
  floatBox(T.lo, T.hi, B);
  for (int k = 0; k < 3; ++k) B.k[k] = -1e30f;
  data.planes.emplace_back();
  data.floatPlanes.emplace_back();
  ++data.nodeElements;
  return static_cast<int>(data.triangles.size() - 1);
}

// The gap between the boxes (c, h) and (pc, ph) (centres, half sizes) along the axis farthest
// apart (<= 0: they overlap).
inline double boxGap(const Vec3& c, const Vec3& h, const Vec3& pc, const Vec3& ph) {
  return ((c - pc).cwiseAbs() - (h + ph)).maxCoeff();
}

// Scene order of a triangle: the order of the exact scan.
inline std::int64_t keyOf(const CandidateQueryData::Triangle& T) {
  return (static_cast<std::int64_t>(T.obstacle) << 32) | static_cast<std::uint32_t>(T.triangle);
}

// Depth-first descent of the database's linear octree (nodes with the bounds of their
// samples): keeps at each node the triangles that may be within eps of its samples' box and
// records the nodes of level `blockLevel` as blocks.
struct Traversal {
  const LimbSampleDatabase& db;
  const Scene& scene;
  float reach;  // eps plus the float tests' error bound
  CandidateQueryData& data;
  CandidateResult& result;
  int blockLevel;

  int* list(std::size_t at, std::size_t count) {
    if (data.active.size() < at + count) data.active.resize(std::max(2 * data.active.size(), at + count));
    return data.active.data() + at;
  }

  // Refines the node elements of [begin, end) larger than the biggest of the nodes
  // [first, first + k) of `level` into their sub-nodes (or triangles) within reach of those
  // nodes' union box, down to that size. @return the end of the new list written at `end`, or
  // 0 when no element needed it.
  std::size_t refine(int level, int first, int k, std::size_t begin, std::size_t end) {
    const LimbSampleDatabase::IndexBoxes& f = db.indexBoxes(level);
    const std::vector<LimbSampleDatabase::IndexNode>& nodes = db.indexLevel(level);
    // Nodes are refined to the children's size, not below eps / 2: smaller ones would prune
    // little more and only add elements (the exact test descends them per sample).
    float size = 0.5f * reach;
    Vec3 lo = Vec3::Constant(HUGE_VAL), hi = Vec3::Constant(-HUGE_VAL);
    for (int j = 0; j < k; ++j) {
      const auto o = static_cast<std::size_t>(first + j);
      size = std::max({size, f.h[0][o], f.h[1][o], f.h[2][o]});
      lo = lo.cwiseMin(Vec3(nodes[o].lo[0], nodes[o].lo[1], nodes[o].lo[2]));
      hi = hi.cwiseMax(Vec3(nodes[o].hi[0], nodes[o].hi[1], nodes[o].hi[2]));
    }
    const Vec3 pc = 0.5 * (lo + hi), ph = 0.5 * (hi - lo);  // the union box
    auto big = [&](int e) {
      const CandidateQueryData::NodeBound& B = data.bounds[static_cast<std::size_t>(e)];
      return data.triangles[static_cast<std::size_t>(e)].node >= 0 && std::max({B.h[0], B.h[1], B.h[2]}) > size;
    };
    bool any = false;
    for (std::size_t i = begin; i < end && !any; ++i) any = big(data.active[i]);
    if (!any) return 0;
    std::size_t w = end;
    auto push = [&](int e) { *list(w++, 1) = e; };
    std::vector<int>& stack = data.bvhStack;
    for (std::size_t i = begin; i < end; ++i) {
      const int e = data.active[i];
      if (!big(e)) {
        push(e);
        continue;
      }
      const int o = data.triangles[static_cast<std::size_t>(e)].obstacle;
      const Obstacle& ob = scene.obstacle(static_cast<std::size_t>(o));
      const CandidateQueryData::Frame& X_LO = data.frames[static_cast<std::size_t>(o)];
      stack.clear();
      stack.push_back(data.triangles[static_cast<std::size_t>(e)].node);
      detail::withBvh(ob, [&](const auto& bvh) {
        while (!stack.empty()) {
          const int node = stack.back();
          stack.pop_back();
          for (const int child : {bvh.left(node), bvh.right(node)}) {
            if (bvh.leaf(child)) {
              CandidateQueryData::Triangle T;
              CandidateQueryData::Plane P;
              if (!prepareTriangle(data.query, ob, o, static_cast<std::size_t>(bvh.primitive(child)), T, P)) continue;
              if (boxGap(0.5 * (T.lo + T.hi), 0.5 * (T.hi - T.lo), pc, ph) > reach) continue;
              push(addTriangle(data, T, P));
              continue;
            }
            Vec3 c, h;
            nodeBox(bvh.axis(child), bvh.centre(child), bvh.extent(child), X_LO, c, h);
            if (boxGap(c, h, pc, ph) > reach) continue;
            if (h.maxCoeff() <= size)
              push(addNode(data, o, child, c, h));
            else
              stack.push_back(child);
          }
        }
        return 0;
      });
    }
    return w;
  }

  // The box tests of data.active[begin, begin + n) against the k nodes from `first` of `level`:
  // data.keep[8 i + j] says whether triangle i may be within eps of node j.
  void testChildren(int level, int first, int k, std::size_t begin, std::size_t n) {
    const LimbSampleDatabase::IndexBoxes& f = db.indexBoxes(level);
    if (data.keep.size() < 8 * n) data.keep.resize(8 * n);
    const std::size_t o = static_cast<std::size_t>(first);
    childTests(level <= blockLevel + 1, f.c[0].data() + o, f.c[1].data() + o, f.c[2].data() + o, f.h[0].data() + o,
               f.h[1].data() + o, f.h[2].data() + o, data.bounds.data(), data.active.data() + begin,
               static_cast<int>(n), reach, data.keep.data());
    result.triangleTests += static_cast<int>(n) * k;
  }

  // Children lists at end + j n (j < k), their sizes in counts; the keep flags are consumed
  // before the descent overwrites them.
  void childLists(int k, bool same, std::size_t begin, std::size_t end, std::size_t n, std::size_t (&counts)[8]) {
    for (int j = 0; j < k; ++j) {
      int* out = data.active.data() + end + static_cast<std::size_t>(j) * n;
      const int* in = data.active.data() + begin;
      std::size_t c = 0;
      if (same) {
        std::copy(in, in + n, out);
        c = n;
      } else {
        const int* kj = data.keep.data() + j;
        for (std::size_t i = 0; i < n; ++i) {
          out[c] = in[i];
          c += kj[8 * i];
        }
      }
      counts[j] = c;
    }
  }

  // A node of the block level with its triangles data.active[b, b + count): one block.
  void addBlock(const LimbSampleDatabase::IndexNode& node, std::size_t b, std::size_t count) {
    const std::size_t base = static_cast<std::size_t>(data.blockTriangleCount);
    if (data.blockTriangles.size() < base + count)
      data.blockTriangles.resize(std::max(2 * data.blockTriangles.size(), base + count));
    bool hasNodes = false;
    for (std::size_t i = b; i < b + count; ++i) {
      const int t = data.active[i];
      data.blockTriangles[base + (i - b)] = t;
      hasNodes = hasNodes || data.triangles[static_cast<std::size_t>(t)].node >= 0;
    }
    // Triangles from refined nodes come in tree order: the exact scan reads a block's
    // triangles in scene order (its result depends on the order only among equally near ones).
    if (!hasNodes && data.nodeElements > 0)
      std::sort(data.blockTriangles.begin() + static_cast<std::ptrdiff_t>(base),
                data.blockTriangles.begin() + static_cast<std::ptrdiff_t>(base + count), [&](int u, int v) {
                  return keyOf(data.triangles[static_cast<std::size_t>(u)]) <
                         keyOf(data.triangles[static_cast<std::size_t>(v)]);
                });
    data.blockTriangleCount += static_cast<int>(count);
    data.blocks.push_back({node.first, node.last, static_cast<int>(base), static_cast<int>(base + count), hasNodes});
  }

  // The nodes [first, last) (at most 8) of `level`, each with the triangles of
  // data.active[begin, end) that it may be within eps of; data.active[end, ...) is free
  // scratch. `same`: a single node holding the same samples as its parent, hence the same
  // box: no new test.
  void visit(int level, int first, int last, std::size_t begin, std::size_t end, bool same) {
    const int k = last - first;
    if (!same && data.nodeElements > 0) {
      const std::size_t w = refine(level, first, k, begin, end);
      if (w > 0) {
        begin = end;
        end = w;
      }
    }
    const std::size_t n = end - begin;
    list(end, static_cast<std::size_t>(k) * n);  // room for the children's lists
    if (!same) testChildren(level, first, k, begin, n);
    std::size_t counts[8];
    childLists(k, same, begin, end, n, counts);
    const std::vector<LimbSampleDatabase::IndexNode>& nodes = db.indexLevel(level);
    for (int j = 0; j < k; ++j) {
      if (counts[j] == 0) continue;
      ++result.nodesVisited;
      const std::size_t b = end + static_cast<std::size_t>(j) * n, e = b + counts[j];
      const LimbSampleDatabase::IndexNode& node = nodes[static_cast<std::size_t>(first + j)];
      if (level == blockLevel) {
        addBlock(node, b, counts[j]);
        continue;
      }
      // A later sibling's list lies after this one: the descent's scratch starts past all k.
      const std::size_t scratch = end + static_cast<std::size_t>(k) * n;
      if (j + 1 == k) {
        visit(level - 1, node.childBegin, node.childEnd, b, e, node.childEnd - node.childBegin == 1);
      } else {
        // Move the list to the scratch start so the child's own scratch does not overwrite
        // the siblings' lists.
        list(scratch, counts[j]);
        std::copy(data.active.begin() + static_cast<std::ptrdiff_t>(b),
                  data.active.begin() + static_cast<std::ptrdiff_t>(e),
                  data.active.begin() + static_cast<std::ptrdiff_t>(scratch));
        visit(level - 1, node.childBegin, node.childEnd, scratch, scratch + counts[j],
              node.childEnd - node.childBegin == 1);
      }
    }
  }
};

// Obstacles with at most this many triangles, or mostly inside the box, are scanned whole:
// their BVH would cost more.
constexpr std::size_t kScanTriangles = 64;

// The triangles of `ob` whose world AABB may intersect boxW, increasing (a superset of those
// whose AABB does: the caller tests each one exactly). Large obstacles descend their BVH
// (OBBRSS in the obstacle frame): an inner node is kept when the bounding sphere of its OBB
// (widened by a rounding slack) meets boxW, so the cost follows the triangles near the box,
// not the mesh; leaves are kept untested (the caller's exact test follows). Sorting keeps the
// scan order of the whole-mesh loop, hence the same ties and results.
void trianglesNear(const Obstacle& ob, const Eigen::AlignedBox3d& boxW, std::vector<int>& out,
                   std::vector<int>& stack) {
  out.clear();
  const std::size_t n = ob.triangleCount();
  // The part of the obstacle's bounds the box covers (axes thinner than 1 cm count whole):
  // above 1/32 so many triangles are kept that the scan's quick rejects cost less than the
  // descent and the sort (10^5-triangle terrain under a HyQ leg: +17 % instructions).
  double covered = 1;
  const Eigen::AlignedBox3d& b = ob.bounds();
  for (int a = 0; a < 3; ++a) {
    const double len = b.max()[a] - b.min()[a];
    if (len < 0.01) continue;
    covered *= std::max(0.0, std::min(b.max()[a], boxW.max()[a]) - std::max(b.min()[a], boxW.min()[a])) / len;
  }
  if (n <= kScanTriangles || covered > 1.0 / 32) {
    for (std::size_t t = 0; t < n; ++t) out.push_back(static_cast<int>(t));
    return;
  }
  const Mat3 R = ob.pose().linear();
  const Vec3 p = ob.pose().translation();
  const Vec3 lo = boxW.min(), hi = boxW.max();
  stack.clear();
  stack.push_back(0);
  detail::withBvh(ob, [&](const auto& bvh) {
    while (!stack.empty()) {
      const int i = stack.back();
      stack.pop_back();
      if (bvh.leaf(i)) {
        out.push_back(bvh.primitive(i));
        continue;
      }
      const Vec3 c = R * bvh.centre(i) + p;
      const double r = bvh.extent(i).norm() * (1 + 1e-12) + 1e-9 * (1 + c.cwiseAbs().maxCoeff());
      if (((c.array() - r) > hi.array()).any() || ((c.array() + r) < lo.array()).any()) continue;
      stack.push_back(bvh.right(i));
      stack.push_back(bvh.left(i));
    }
    return 0;
  });
  std::sort(out.begin(), out.end());
}

// The query of a database at X_WL: its bounds inflated by eps, in L and as a world AABB, and
// the request's surface and facing filters.
void setUpQuery(const LimbSampleDatabase& db, const Iso3& X_WL, const CandidateRequest& request, double eps,
                CandidateQueryData::Query& q) {
  q.boxL = db.bounds();
  q.boxL.min().array() -= eps;
  q.boxL.max().array() += eps;
  q.boxW.setEmpty();
  for (int i = 0; i < 8; ++i) q.boxW.extend(X_WL * q.boxL.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
  q.X_LW = X_WL.inverse();
  q.limbRootW = X_WL.translation();
  q.cone = request.surface.restricts();
  q.minDot = std::cos(request.surface.maxAngle);
  q.up = request.surface.up.normalized();
  q.facing = request.facingLimbRoot;
}

// A large obstacle enters as its BVH's root node, refined during the descent only where the
// octree's boxes are near (multi-resolution: the cost follows the samples near the scene, not
// the triangle density). Every vertex lies in the obstacle's bounds: the norm of their farthest
// corner in L, returned, bounds the offsets of any triangle the refinement may add.
double addObstacleRoot(const Scene& scene, const Obstacle& ob, std::size_t o, CandidateQueryData& data) {
  const CandidateQueryData::Query& q = data.query;
  if (data.frames.size() < scene.size()) data.frames.resize(scene.size());
  CandidateQueryData::Frame& F = data.frames[o];
  F.R = q.X_LW.linear() * ob.pose().linear();
  F.p = q.X_LW * ob.pose().translation();
  double offsets = 0;
  for (int i = 0; i < 8; ++i)
    offsets = std::max(offsets, (q.X_LW * ob.bounds().corner(static_cast<Eigen::AlignedBox3d::CornerType>(i))).norm());
  Vec3 c, h;
  detail::withBvh(ob, [&](const auto& bvh) {
    nodeBox(bvh.axis(0), bvh.centre(0), bvh.extent(0), F, c, h);
    return 0;
  });
  if (boxGap(c, h, q.boxL.center(), 0.5 * q.boxL.sizes()) <= 0) addNode(data, static_cast<int>(o), 0, c, h);
  return offsets;
}

// A smaller obstacle enters triangle by triangle (its triangles near the query box), which
// costs less for it. @return the largest plane / edge offset of the triangles kept.
double addObstacleTriangles(const Obstacle& ob, std::size_t o, CandidateQueryData& data) {
  double offsets = 0;
  trianglesNear(ob, data.query.boxW, data.nearTriangles, data.bvhStack);
  for (const int ti : data.nearTriangles) {
    CandidateQueryData::Triangle T;
    CandidateQueryData::Plane P;
    if (!prepareTriangle(data.query, ob, static_cast<int>(o), static_cast<std::size_t>(ti), T, P)) continue;
    addTriangle(data, T, P);
    offsets = std::max({offsets, std::abs(P.na), std::abs(P.ka), std::abs(P.kb), std::abs(P.kc)});
  }
  return offsets;
}

}  // namespace

void collectCandidateBlocks(const LimbSampleDatabase& db, const Scene& scene, const Iso3& X_WL,
                            const CandidateRequest& request, CandidateResult& result, CandidateQueryData& data) {
  result.clear();
  data.triangles.clear();
  data.bounds.clear();
  data.planes.clear();
  data.floatPlanes.clear();
  data.blocks.clear();
  data.blockTriangleCount = 0;
  data.nodeElements = 0;
  if (db.size() == 0 || scene.empty()) return;
  const double eps = std::max(0.0, request.epsilon);
  CandidateQueryData::Query& q = data.query;
  setUpQuery(db, X_WL, request, eps, q);
  double offsets = 0;  // largest plane / edge offset of the kept triangles
  for (std::size_t o = 0; o < scene.size(); ++o) {
    const Obstacle& ob = scene.obstacle(o);
    if (!request.filter.accepts(ob) || !ob.bounds().intersects(q.boxW)) continue;
    offsets = std::max(offsets, ob.triangleCount() > request.nodeTriangles ? addObstacleRoot(scene, ob, o, data)
                                                                           : addObstacleTriangles(ob, o, data));
  }
  if (data.triangles.empty()) return;
  // The block filter's float distances n.p - k (|n| = 1) err by less than about 8 float
  // epsilons (6e-8) times |p|_1 + |k| (rounding of p, n and k, three products and sums, the
  // subtraction); floatMargin is 8 times that bound, so its decisions are those of exact
  // arithmetic (docs/contact-generation.md).
  const Vec3 extent = db.bounds().min().cwiseAbs().cwiseMax(db.bounds().max().cwiseAbs());
  data.floatMargin = 1e-6 + 4e-6 * (extent.sum() + offsets);
  // Triangle lists: each level of the descent uses at most 9 lists of at most all the
  // triangles (its nodes' lists and the next level's input); refined lists grow it on demand.
  const std::size_t nt = data.triangles.size();
  const int top = db.indexLevels() - 1;
  const std::size_t room = nt * (9 * static_cast<std::size_t>(top + 1) + 1);
  if (data.active.size() < room) data.active.resize(room);  // grown, never cleared
  for (std::size_t t = 0; t < nt; ++t) data.active[t] = static_cast<int>(t);
  // The float node tests err by less than floatMargin (as the block filter's distances):
  // widening their reach by it keeps every triangle the exact test could accept.
  const float reach = static_cast<float>(eps + kSlack + data.floatMargin);
  Traversal tr{db, scene, reach, data, result, std::min(top, std::max(0, request.blockLevels))};
  // Children are visited in Morton order and samples are stored in that order: blocks come
  // out by increasing sample index.
  const int topCount = static_cast<int>(db.indexLevel(top).size());
  for (int i = 0; i < topCount; i += 8) tr.visit(top, i, std::min(topCount, i + 8), 0, nt, false);
  result.trianglesConsidered = static_cast<int>(data.triangles.size()) - data.nodeElements;
}

namespace {

inline double dot3(const double* u, const Vec3& p) { return u[0] * p.x() + u[1] * p.y() + u[2] * p.z(); }

// The point of triangle ti nearest to p (L), given its plane distance dp and its most violated
// edge distance `out` (min(0, s_a, s_b, s_c)): the plane projection when p projects inside.
inline Vec3 pointOnTriangle(const CandidateQueryData::Plane& P, const CandidateQueryData::Triangle& T, const Vec3& p,
                            double dp, double out) {
  if (out >= 0) return p - dp * Vec3(P.n[0], P.n[1], P.n[2]);
  return closestPointOnTriangle(p, T.a, T.b, T.c);
}

inline Vec3 pointOnTriangle(const CandidateQueryData& data, int ti, const Vec3& p, double dp, double out) {
  return pointOnTriangle(data.planes[static_cast<std::size_t>(ti)], data.triangles[static_cast<std::size_t>(ti)], p, dp,
                         out);
}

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
    const Vec3 x = pointOnTriangle(data, ti, p, dp, out);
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

void fillCandidate(const Iso3& X_WL, const CandidateQueryData::Triangle& T, int sample, double best,
                   const Vec3& bestPoint, Candidate& out) {
  out.sample = sample;
  out.distance = std::sqrt(best);
  out.point = X_WL * bestPoint;
  out.obstacle = T.obstacle;
  out.triangle = T.triangle;
  out.normal = T.nW;
}

void fillCandidate(const Iso3& X_WL, const CandidateQueryData& data, int sample, double best, int bestT,
                   const Vec3& bestPoint, Candidate& out) {
  fillCandidate(X_WL, data.triangles[static_cast<std::size_t>(bestT)], sample, best, bestPoint, out);
}

// The nearest usable triangle of a block whose elements include BVH nodes, as the exact scan
// (nearestTriangle) would find it over all the triangles under them in scene order. A branch
// and bound (children whose OBB is farther than the best so far are not descended) meets the
// triangles near the minimum; the scan's result depends only on those whose lower bound is
// within kBoundSlack of it (a farther one can never become or displace the best: its distance
// exceeds the minimum by more than rounding), so they are sorted into scene order and scanned
// with nearestTriangle's arithmetic and tie rule: the same triangle, point and distance.
struct Nearest {
  double best = 0;   // squared distance: eps^2, then the best's
  int element = -1;  // the best's element index, or -1 when it came from a node's subtree
  bool found = false;
  CandidateQueryData::Triangle T;  // the best triangle and its plane (prepared for the query)
  CandidateQueryData::Plane P;
  Vec3 point;
};

constexpr double kBoundSlack = 1e-9;  // m
inline double looseLimit(double best) {
  const double d = std::sqrt(best) + kBoundSlack;
  return d * d;
}

void nearestInBlock(const Scene& scene, const CandidateQueryData& data, const CandidateQueryData::Block& B,
                    const Vec3& p, Nearest& r) {
  std::vector<int>& stack = data.searchStack;
  std::vector<CandidateQueryData::Met>& met = data.met;
  met.clear();
  double best = r.best, limit = looseLimit(best);
  auto meet = [&](const CandidateQueryData::Triangle& T, const CandidateQueryData::Plane& P, int element) {
    const double dp = dot3(P.n, p) - P.na;
    const double sa = dot3(P.ea, p) - P.ka, sb = dot3(P.eb, p) - P.kb, sc = dot3(P.ec, p) - P.kc;
    const double out = std::min(std::min(sa, sb), std::min(sc, 0.0));
    const double lb = dp * dp + out * out;
    if (lb > limit) return;
    met.push_back({T, P, dp, out, lb, element});
    const Vec3 x = pointOnTriangle(P, T, p, dp, out);
    const double d2 = (x - p).squaredNorm();
    if (d2 < best) {
      best = d2;
      limit = looseLimit(best);
    }
  };
  for (int k = B.triBegin; k < B.triEnd; ++k) {
    const int e = data.blockTriangles[static_cast<std::size_t>(k)];
    const CandidateQueryData::Triangle& E = data.triangles[static_cast<std::size_t>(e)];
    if (E.node < 0) {
      meet(E, data.planes[static_cast<std::size_t>(e)], e);
      continue;
    }
    const Obstacle& ob = scene.obstacle(static_cast<std::size_t>(E.obstacle));
    const CandidateQueryData::Frame& X_LO = data.frames[static_cast<std::size_t>(E.obstacle)];
    // The point in the obstacle frame: the distance to a node's OBB (in its own axes) bounds
    // the distance to its triangles from below.
    const Vec3 p_O = X_LO.R.transpose() * (p - X_LO.p);
    const double slack = 1e-9 * (1 + p_O.cwiseAbs().maxCoeff());
    stack.clear();
    stack.push_back(E.node);
    detail::withBvh(ob, [&](const auto& bvh) {
      while (!stack.empty()) {
        const int node = stack.back();
        stack.pop_back();
        for (const int child : {bvh.left(node), bvh.right(node)}) {
          const Vec3 u = bvh.axis(child).transpose() * (p_O - bvh.centre(child));
          // Lower bound of the distance to the triangles under the child, less a rounding slack.
          const Vec3 excess = (u.cwiseAbs() - bvh.extent(child) - Vec3::Constant(slack)).cwiseMax(0.0);
          if (excess.squaredNorm() > limit) continue;
          if (!bvh.leaf(child)) {
            stack.push_back(child);
            continue;
          }
          CandidateQueryData::Triangle T;
          CandidateQueryData::Plane P;
          if (prepareTriangle(data.query, ob, E.obstacle, static_cast<std::size_t>(bvh.primitive(child)), T, P))
            meet(T, P, -1);
        }
      }
      return 0;
    });
  }
  // The scan over the triangles near the minimum, in scene order.
  std::sort(met.begin(), met.end(),
            [](const CandidateQueryData::Met& a, const CandidateQueryData::Met& b) { return keyOf(a.T) < keyOf(b.T); });
  for (const CandidateQueryData::Met& m : met) {
    if (m.lb > limit) continue;  // far from the minimum: cannot change the scan's result
    if (m.dp * m.dp > r.best || m.lb > r.best) continue;
    const Vec3 x = pointOnTriangle(m.P, m.T, p, m.dp, m.out);
    const double d2 = (x - p).squaredNorm();
    if (d2 < r.best || (d2 == r.best && !r.found)) {
      r.best = d2;
      r.element = m.element;
      r.found = true;
      r.T = m.T;
      r.P = m.P;
      r.point = x;
    }
  }
}

}  // namespace

bool evaluateCandidate(const LimbSampleDatabase& db, const Scene& scene, const Iso3& X_WL, double epsilon,
                       const CandidateQueryData& data, int block, int sample, Candidate& out) {
  const CandidateQueryData::Block& B = data.blocks[static_cast<std::size_t>(block)];
  const double eps = std::max(0.0, epsilon);
  if (B.nodes) {
    Nearest r;
    r.best = eps * eps;
    nearestInBlock(scene, data, B, db.position(sample), r);
    if (!r.found) return false;
    fillCandidate(X_WL, r.T, sample, r.best, r.point, out);
    return true;
  }
  double best = eps * eps;
  int bestT = -1;
  Vec3 bestPoint;
  if (!nearestTriangle(data, data.blockTriangles.data() + B.triBegin, B.triEnd - B.triBegin, db.position(sample), best,
                       bestT, bestPoint))
    return false;
  fillCandidate(X_WL, data, sample, best, bestT, bestPoint, out);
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
  auto bounds = [](const float* P, float px, float py, float pz, float& lb, float& m) {
    const float dp = P[0] * px + P[1] * py + P[2] * pz - P[3];
    const float sa = P[4] * px + P[5] * py + P[6] * pz - P[7];
    const float sb = P[8] * px + P[9] * py + P[10] * pz - P[11];
    const float sc = P[12] * px + P[13] * py + P[14] * pz - P[15];
    const float mab = sb < sa ? sb : sa;
    m = sc < mab ? sc : mab;
    const float o = 0.5f * (m - std::fabs(m));  // min(m, 0), exactly
    lb = dp * dp + o * o;
  };
  {  // the first triangle sets the bounds
    const float* P = planes[0]->v;
    for (int j = 0; j < n; ++j) {  // n is a multiple of 8
      float lb, m;
      bounds(P, x[j], y[j], z[j], lb, m);
      best[j] = lb;
      second[j] = HUGE_VALF;
      inside[j] = m;
      which[j] = 0;
    }
  }
  for (int t = 1; t < count; ++t) {
    // The plane's values copied to locals: the stores below may alias planes[t] as far as the
    // compiler knows, and reading them per sample would cost more than the arithmetic.
    float P[16];
    for (int k = 0; k < 16; ++k) P[k] = planes[t]->v[k];
    const float tf = static_cast<float>(t);
    for (int j0 = 0; j0 < n; j0 += 8) {
      for (int j = j0; j < j0 + 8; ++j) {  // fixed trip count: whole vectors, no epilogue
        float lb, m;
        bounds(P, x[j], y[j], z[j], lb, m);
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

namespace {

// The block filter's thresholds for a query of radius eps whose float bounds err by less than
// `margin` (docs/contact-generation.md); they carry one margin more. `lead` bounds
// (sqrt(best) + 4 margin)^2 - best for best <= reject (no square root per sample); below
// `accept` a sample is within eps for certain.
struct FilterThresholds {
  double eps2 = 0;
  float reject = 0, insideMin = 0, lead = 0, accept = 0;
};

FilterThresholds filterThresholds(double eps, double margin) {
  FilterThresholds f;
  f.eps2 = eps * eps;
  f.reject = static_cast<float>((eps + 2 * margin) * (eps + 2 * margin));
  f.insideMin = static_cast<float>(3 * margin);
  const double leadMargin = 5 * margin;
  f.lead = static_cast<float>(2 * leadMargin * (eps + 2 * margin) + leadMargin * leadMargin);
  const double acceptDistance = std::max(0.0, eps - 3 * margin);
  f.accept = static_cast<float>(acceptDistance * acceptDistance);
  return f;
}

// A block with triangles found under BVH nodes: an exact test per sample; the triangles found
// join the elements.
void exactBlock(const LimbSampleDatabase& db, const Scene& scene, const CandidateQueryData::Block& B, double eps2,
                CandidateResult& result, CandidateQueryData& data) {
  for (int i = B.first; i < B.last; ++i) {
    Nearest r;
    r.best = eps2;
    nearestInBlock(scene, data, B, db.position(i), r);
    if (!r.found) continue;
    result.candidates.push_back({i, r.element >= 0 ? r.element : addTriangle(data, r.T, r.P)});
  }
}

// The float filter of a block's samples against its triangles, then per sample: rejected,
// accepted, decided by the exact plane distance, or by the exact scan.
void filteredBlock(const LimbSampleDatabase& db, const CandidateQueryData::Block& B, const FilterThresholds& f,
                   CandidateResult& result, CandidateQueryData& data) {
  const int nt = B.triEnd - B.triBegin;
  const int n = B.last - B.first;
  const int* tris = data.blockTriangles.data() + B.triBegin;
  const int n8 = (n + 7) & ~7;  // the float arrays are padded past the last sample
  if (static_cast<int>(data.best.size()) < n8) {
    data.best.resize(static_cast<std::size_t>(n8));
    data.second.resize(static_cast<std::size_t>(n8));
    data.bestInside.resize(static_cast<std::size_t>(n8));
    data.bestTriangle.resize(static_cast<std::size_t>(n8));
  }
  if (result.candidates.capacity() < result.candidates.size() + static_cast<std::size_t>(n))
    result.candidates.reserve(2 * (result.candidates.size() + static_cast<std::size_t>(n)));
  if (data.blockPlanes.size() < static_cast<std::size_t>(nt)) data.blockPlanes.resize(static_cast<std::size_t>(nt));
  for (int t = 0; t < nt; ++t)
    data.blockPlanes[static_cast<std::size_t>(t)] = &data.floatPlanes[static_cast<std::size_t>(tris[t])];
  blockFilter(db.xs() + B.first, db.ys() + B.first, db.zs() + B.first, n8, data.blockPlanes.data(), nt,
              data.best.data(), data.second.data(), data.bestInside.data(), data.bestTriangle.data());
  const double* pos = db.positions();
  for (int j = 0; j < n; ++j) {
    const std::size_t sj = static_cast<std::size_t>(j);
    const float lb = data.best[sj];
    // Farther than eps from every triangle, float rounding included.
    if (lb > f.reject) continue;
    const int i = B.first + j;
    // The point projects inside its best triangle and every other one is farther by more
    // than the float error: that triangle is the nearest, at its plane distance.
    const bool nearest = (data.bestInside[sj] >= f.insideMin) && (data.second[sj] > lb + f.lead);
    if (nearest && lb <= f.accept) {  // and within eps by more than the float error
      result.candidates.push_back({i, tris[static_cast<int>(data.bestTriangle[sj])]});
      continue;
    }
    const Vec3 p(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]);
    if (nearest) {  // near eps: the exact plane distance decides
      const int ti = tris[static_cast<int>(data.bestTriangle[sj])];
      const CandidateQueryData::Plane& P = data.planes[static_cast<std::size_t>(ti)];
      const double dp = dot3(P.n, p) - P.na;
      if (dp * dp > f.eps2) continue;
      const Vec3 x = pointOnTriangle(data, ti, p, dp, 0.0);
      if ((x - p).squaredNorm() > f.eps2) continue;
      result.candidates.push_back({i, ti});
      continue;
    }
    double best = f.eps2;
    int bestT = -1;
    Vec3 bestPoint;
    if (!nearestTriangle(data, tris, nt, p, best, bestT, bestPoint)) continue;  // the exact scan
    result.candidates.push_back({i, bestT});
  }
}

}  // namespace

void findCandidates(const LimbSampleDatabase& db, const Scene& scene, const Iso3& X_WL, const CandidateRequest& request,
                    CandidateResult& result, CandidateQueryData& data) {
  collectCandidateBlocks(db, scene, X_WL, request, result, data);
  // Children are visited 0..7 and samples are stored in that (Morton) order: blocks, hence
  // the candidates, come out sorted by sample index.
  const FilterThresholds f = filterThresholds(std::max(0.0, request.epsilon), data.floatMargin);
  for (std::size_t b = 0; b < data.blocks.size(); ++b) {
    const CandidateQueryData::Block& B = data.blocks[b];
    const int nt = B.triEnd - B.triBegin;
    const int n = B.last - B.first;
    result.samplesTested += n;
    result.triangleTests += n * nt;
    result.exactTests += n * nt;
    if (B.nodes)
      exactBlock(db, scene, B, f.eps2, result, data);
    else
      filteredBlock(db, B, f, result, data);
  }
}

void resolveCandidate(const LimbSampleDatabase& db, const Iso3& X_WL, const CandidateQueryData& data,
                      const CandidateRef& ref, Candidate& out) {
  // The nearest point as nearestTriangle computes it for that triangle (same bits).
  const Vec3 p = db.position(ref.sample);
  const CandidateQueryData::Plane& P = data.planes[static_cast<std::size_t>(ref.triangle)];
  const double dp = dot3(P.n, p) - P.na;
  const double sa = dot3(P.ea, p) - P.ka, sb = dot3(P.eb, p) - P.kb, sc = dot3(P.ec, p) - P.kc;
  const Vec3 x = pointOnTriangle(data, ref.triangle, p, dp, std::min(std::min(sa, sb), std::min(sc, 0.0)));
  fillCandidate(X_WL, data, ref.sample, (x - p).squaredNorm(), ref.triangle, x, out);
}

std::vector<Candidate> resolveCandidates(const LimbSampleDatabase& db, const Iso3& X_WL, const CandidateResult& result,
                                         const CandidateQueryData& data) {
  std::vector<Candidate> out(result.candidates.size());
  for (std::size_t k = 0; k < out.size(); ++k) resolveCandidate(db, X_WL, data, result.candidates[k], out[k]);
  return out;
}

}  // namespace acyclic
