#include "acyclic/reachability/convex_hull.hpp"

#include <libqhullcpp/Qhull.h>
#include <libqhullcpp/QhullError.h>
#include <libqhullcpp/QhullFacetList.h>
#include <libqhullcpp/QhullVertexSet.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <sstream>
#include <unordered_map>

#include "acyclic/core/error.hpp"

namespace acyclic {

bool ConvexPolytope::contains(const Vec3& p, double tolerance) const {
  for (const auto& h : planes) {
    if (h.head<3>().dot(p) > h[3] + tolerance) return false;
  }
  return !planes.empty();
}

double ConvexPolytope::signedPlaneDistance(const Vec3& p) const {
  double worst = -std::numeric_limits<double>::infinity();
  for (const auto& h : planes) worst = std::max(worst, h.head<3>().dot(p) - h[3]);
  return worst;
}

double ConvexPolytope::volume() const {
  if (mesh.triangles.empty()) return 0.0;
  // Signed tetrahedra from an interior reference point (the vertex centroid) keep the sum
  // well conditioned far from the origin.
  Vec3 c = Vec3::Zero();
  for (const auto& v : mesh.vertices) c += v;
  c /= static_cast<double>(mesh.vertices.size());
  double v6 = 0;
  for (const auto& t : mesh.triangles) {
    const Vec3 a = mesh.vertices[t[0]] - c, b = mesh.vertices[t[1]] - c, d = mesh.vertices[t[2]] - c;
    v6 += a.dot(b.cross(d));
  }
  return v6 / 6.0;
}

ConvexPolytope convexHull(const std::vector<Vec3>& points) {
  if (points.size() < 4) {
    throw Error("convex hull: " + std::to_string(points.size()) + " points given, at least 4 needed");
  }
  std::vector<double> coords(3 * points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) throw Error("convex hull: point " + std::to_string(i) + " is not finite");
    for (int k = 0; k < 3; ++k) coords[3 * i + k] = points[i][k];
  }
  orgQhull::Qhull qhull;
  std::ostringstream errors;  // qhull writes diagnostics to a stream; keep them out of stderr
  qhull.setErrorStream(&errors);
  qhull.setOutputStream(&errors);
  try {
    qhull.runQhull("", 3, static_cast<int>(points.size()), coords.data(), "Qt");
  } catch (const orgQhull::QhullError& e) {
    std::string why = e.what();
    const auto nl = why.find('\n');
    if (nl != std::string::npos) why.resize(nl);
    throw Error("convex hull of " + std::to_string(points.size()) +
                " points failed (are they all in a plane?): qhull: " + why);
  }

  // Vertices are numbered in increasing input order, so the mesh depends on the point set
  // only, not on qhull's internal vertex order.
  ConvexPolytope out;
  std::vector<int> ids;
  for (const auto& f : qhull.facetList()) {
    if (!f.isGood()) continue;
    for (const auto& v : f.vertices()) ids.push_back(static_cast<int>(v.point().id()));
  }
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  std::unordered_map<int, int> remap;  // input point id -> mesh vertex
  for (int id : ids) {
    remap.emplace(id, static_cast<int>(out.mesh.vertices.size()));
    out.mesh.vertices.push_back(points[static_cast<std::size_t>(id)]);
  }

  const double scale = std::max(out.mesh.bounds().sizes().maxCoeff(), 1e-300);
  std::vector<Vec4> degeneratePlanes;
  for (const auto& f : qhull.facetList()) {
    if (!f.isGood()) continue;
    const auto vs = f.vertices();
    if (vs.size() != 3) continue;  // Qt gives simplicial facets
    int t[3], k = 0;
    for (const auto& v : vs) t[k++] = remap.at(static_cast<int>(v.point().id()));
    const auto hp = f.hyperplane();
    const Vec3 n(hp.coordinates()[0], hp.coordinates()[1], hp.coordinates()[2]);
    const Vec4 plane(n.x(), n.y(), n.z(), -hp.offset());  // qhull: n . x + offset <= 0 inside
    const Vec3& a = out.mesh.vertices[t[0]];
    const Vec3 cr = (out.mesh.vertices[t[1]] - a).cross(out.mesh.vertices[t[2]] - a);
    if (cr.norm() <= 1e-14 * scale * scale) {  // zero-area triangle: half-space only
      degeneratePlanes.push_back(plane);
      continue;
    }
    if (cr.dot(n) < 0) std::swap(t[1], t[2]);
    out.mesh.triangles.emplace_back(t[0], t[1], t[2]);
    out.planes.push_back(plane);
  }
  out.planes.insert(out.planes.end(), degeneratePlanes.begin(), degeneratePlanes.end());
  return out;
}

namespace {

// Index of the point of `pts` (restricted to `pool`) maximising f, ties to the lowest index.
template <class F>
int argmax(const std::vector<int>& pool, F f) {
  int best = -1;
  double bestValue = -std::numeric_limits<double>::infinity();
  for (int i : pool) {
    const double v = f(i);
    if (v > bestValue) bestValue = v, best = i;
  }
  return best;
}

}  // namespace

ConvexPolytope simplifyConvexHull(const ConvexPolytope& hull, const HullSimplificationOptions& options) {
  if (options.maxFaces < 4) {
    throw InputError("", "faces",
                     "at least 4 faces are needed for a closed volume, got " + std::to_string(options.maxFaces));
  }
  if (hull.faceCount() <= options.maxFaces) return hull;
  const auto& P = hull.mesh.vertices;
  std::vector<int> all(P.size());
  std::iota(all.begin(), all.end(), 0);

  // Initial tetrahedron: two far-apart vertices, the farthest from their line, the farthest
  // from their plane.
  const int a = argmax(all, [&](int i) { return -P[i].x(); });
  const int b = argmax(all, [&](int i) { return (P[i] - P[a]).squaredNorm(); });
  const Vec3 ab = (P[b] - P[a]).normalized();
  const int c = argmax(all, [&](int i) {
    const Vec3 r = P[i] - P[a];
    return (r - r.dot(ab) * ab).squaredNorm();
  });
  const Vec3 nrm = (P[b] - P[a]).cross(P[c] - P[a]).normalized();
  const int d = argmax(all, [&](int i) { return std::abs((P[i] - P[a]).dot(nrm)); });
  std::vector<int> subset{a, b, c, d};
  std::sort(subset.begin(), subset.end());
  subset.erase(std::unique(subset.begin(), subset.end()), subset.end());

  auto hullOf = [&](const std::vector<int>& ids) {
    std::vector<Vec3> pts;
    pts.reserve(ids.size());
    for (int i : ids) pts.push_back(P[static_cast<std::size_t>(i)]);
    return convexHull(pts);
  };
  ConvexPolytope current = hullOf(subset);
  const double scale = hull.mesh.bounds().sizes().maxCoeff();
  const double eps = 1e-9 * scale;
  const int k = std::max(1, options.candidates);

  std::vector<char> in(P.size(), 0);
  for (int i : subset) in[static_cast<std::size_t>(i)] = 1;
  std::vector<std::pair<double, int>> outside;
  while (current.faceCount() < options.maxFaces) {
    outside.clear();
    for (int i : all) {
      if (in[static_cast<std::size_t>(i)]) continue;
      const double dist = current.signedPlaneDistance(P[static_cast<std::size_t>(i)]);
      if (dist > eps) outside.emplace_back(-dist, i);
    }
    if (outside.empty()) break;
    const std::size_t m = std::min<std::size_t>(static_cast<std::size_t>(k), outside.size());
    std::partial_sort(outside.begin(), outside.begin() + static_cast<long>(m), outside.end());
    int best = -1;
    double bestVolume = -1;
    ConvexPolytope bestHull;
    for (std::size_t j = 0; j < m; ++j) {
      std::vector<int> trial = subset;
      trial.push_back(outside[j].second);
      ConvexPolytope h = hullOf(trial);
      if (h.faceCount() > options.maxFaces) continue;
      const double vol = h.volume();
      if (vol > bestVolume) bestVolume = vol, best = outside[j].second, bestHull = std::move(h);
    }
    if (best < 0) break;
    subset.push_back(best);
    in[static_cast<std::size_t>(best)] = 1;
    current = std::move(bestHull);
  }
  return current;
}

namespace {
// Ends of `poly`'s edges clipped to the half-spaces of `other` (Cyrus-Beck), appended to out.
void clippedEdges(const ConvexPolytope& poly, const ConvexPolytope& other, std::vector<Vec3>& out) {
  std::vector<std::pair<int, int>> edges;
  edges.reserve(3 * poly.mesh.triangles.size());
  for (const auto& t : poly.mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int i = t[k], j = t[(k + 1) % 3];
      edges.emplace_back(std::min(i, j), std::max(i, j));
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  for (const auto& [i, j] : edges) {
    const Vec3& p0 = poly.mesh.vertices[static_cast<std::size_t>(i)];
    const Vec3& p1 = poly.mesh.vertices[static_cast<std::size_t>(j)];
    double t0 = 0, t1 = 1;
    bool inside = true;
    for (const auto& h : other.planes) {
      // Points on a plane (within rounding) count as inside: a polytope intersected with
      // itself keeps all of its volume.
      double f0 = h.head<3>().dot(p0) - h[3], f1 = h.head<3>().dot(p1) - h[3];
      if (f0 > 0 && f0 < 1e-10) f0 = 0;
      if (f1 > 0 && f1 < 1e-10) f1 = 0;
      if (f0 > 0 && f1 > 0) {
        inside = false;
        break;
      }
      if (f0 > 0) t0 = std::max(t0, f0 / (f0 - f1));
      if (f1 > 0) t1 = std::min(t1, f0 / (f0 - f1));
      if (t0 > t1) {
        inside = false;
        break;
      }
    }
    if (!inside) continue;
    out.push_back(p0 + t0 * (p1 - p0));
    out.push_back(p0 + t1 * (p1 - p0));
  }
}
}  // namespace

ConvexPolytope intersectConvexPolytopes(const ConvexPolytope& a, const ConvexPolytope& b) {
  std::vector<Vec3> points;
  clippedEdges(a, b, points);
  clippedEdges(b, a, points);
  try {
    return convexHull(points);
  } catch (const Error&) {
    return ConvexPolytope();  // no volume in common
  }
}

double hullCoverage(const ConvexPolytope& hull, const ConvexPolytope& reference) {
  const double v = reference.volume();
  if (!(v > 0)) return 0.0;
  return std::clamp(intersectConvexPolytopes(hull, reference).volume() / v, 0.0, 1.0);
}

}  // namespace acyclic
