#include "convex_gjk.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "acyclic/core/rng.hpp"

namespace acyclic {

ConvexSupport ConvexSupport::polytope(const ConvexPolytope& hull) {
  ConvexSupport s;
  s.vertices_ = hull.mesh.vertices;
  const int n = s.vertexCount();
  for (const auto& v : s.vertices_) s.center_ += v;
  if (n > 0) s.center_ /= n;
  if (n <= 16) return s;  // a linear scan is as fast
  std::vector<std::pair<int, int>> edges;
  edges.reserve(6 * hull.mesh.triangles.size());
  for (const auto& t : hull.mesh.triangles)
    for (int k = 0; k < 3; ++k) {
      const int u = t[k], v = t[(k + 1) % 3];
      edges.emplace_back(u, v);
      edges.emplace_back(v, u);
    }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  s.start_.assign(static_cast<std::size_t>(n) + 1, 0);
  for (const auto& e : edges) ++s.start_[static_cast<std::size_t>(e.first) + 1];
  for (int i = 0; i < n; ++i) s.start_[static_cast<std::size_t>(i) + 1] += s.start_[static_cast<std::size_t>(i)];
  s.neighbours_.reserve(edges.size());
  for (const auto& e : edges) s.neighbours_.push_back(e.second);
  // The walk is only as good as the graph: check it against the scan over directions spread on
  // the sphere, from several starts, and scan when they ever differ (a hull whose mesh left out
  // a vertex or an edge).
  Rng rng(1);
  ConvexSupport scan;
  scan.vertices_ = s.vertices_;
  for (int i = 0; i < 256; ++i) {
    const Vec3 d(rng.normal(), rng.normal(), rng.normal());
    int hw = std::min(n - 1, static_cast<int>(rng.uniform() * n)), hs = 0;
    if (d.dot(s.support(d, hw)) < d.dot(scan.support(d, hs))) {
      s.start_.clear();
      s.neighbours_.clear();
      break;
    }
  }
  return s;
}

ConvexSupport ConvexSupport::box(const Vec3& halfExtents) {
  ConvexSupport s;
  for (int i = 0; i < 8; ++i)
    s.vertices_.emplace_back((i & 1) ? halfExtents.x() : -halfExtents.x(), (i & 2) ? halfExtents.y() : -halfExtents.y(),
                             (i & 4) ? halfExtents.z() : -halfExtents.z());
  return s;
}

ConvexSupport ConvexSupport::sphere(double radius) {
  ConvexSupport s;
  s.vertices_.emplace_back(Vec3::Zero());
  s.radius_ = radius;
  return s;
}

ConvexSupport ConvexSupport::cylinder(double radius, double halfLength) {
  ConvexSupport s;
  s.vertices_.emplace_back(Vec3::Zero());
  s.cylinder_ = true;
  s.cylinderRadius_ = radius;
  s.halfLength_ = halfLength;
  return s;
}

Vec3 ConvexSupport::support(const Vec3& d, int& hint) const {
  if (cylinder_) {
    const double r = std::hypot(d.x(), d.y());
    const double z = d.z() >= 0 ? halfLength_ : -halfLength_;
    if (!(r > 0)) return Vec3(0, 0, z);
    return Vec3(cylinderRadius_ * d.x() / r, cylinderRadius_ * d.y() / r, z);
  }
  const int n = vertexCount();
  int best = (hint >= 0 && hint < n) ? hint : 0;
  double value = vertices_[static_cast<std::size_t>(best)].dot(d);
  if (neighbours_.empty()) {
    for (int i = 0; i < n; ++i) {
      const double x = vertices_[static_cast<std::size_t>(i)].dot(d);
      if (x > value) value = x, best = i;
    }
  } else {
    // Steepest ascent on the edge graph: ends at a vertex no neighbour of which is higher.
    for (;;) {
      int next = best;
      for (int k = start_[static_cast<std::size_t>(best)]; k < start_[static_cast<std::size_t>(best) + 1]; ++k) {
        const int v = neighbours_[static_cast<std::size_t>(k)];
        const double x = vertices_[static_cast<std::size_t>(v)].dot(d);
        if (x > value) value = x, next = v;
      }
      if (next == best) break;
      best = next;
    }
  }
  hint = best;
  Vec3 p = vertices_[static_cast<std::size_t>(best)];
  if (radius_ > 0) {
    const double norm = d.norm();
    if (norm > 0) p += (radius_ / norm) * d;
  }
  return p;
}

namespace {

// The simplex s[0 .. n) (s[n-1] the newest point) is reduced to the part nearest the origin
// and `d` set towards the origin from it; true when the simplex encloses the origin. The usual
// case analysis of the boolean GJK, on the newest point a (the origin lies beyond the
// older points' face, or GJK would have stopped before).
bool lineCase(Vec3* s, int& n, Vec3& d) {
  const Vec3 a = s[1], b = s[0];
  const Vec3 ab = b - a, ao = -a;
  if (ab.dot(ao) > 0) {
    d = ab.cross(ao).cross(ab);
  } else {
    s[0] = a;
    n = 1;
    d = ao;
  }
  return false;
}

bool triangleCase(Vec3* s, int& n, Vec3& d) {
  const Vec3 a = s[2], b = s[1], c = s[0];
  const Vec3 ab = b - a, ac = c - a, ao = -a;
  const Vec3 abc = ab.cross(ac);
  auto edgeAB = [&] {
    s[0] = b;
    s[1] = a;
    n = 2;
    return lineCase(s, n, d);
  };
  if (abc.cross(ac).dot(ao) > 0) {
    if (ac.dot(ao) > 0) {
      s[0] = c;
      s[1] = a;
      n = 2;
      d = ac.cross(ao).cross(ac);
      return false;
    }
    return edgeAB();
  }
  if (ab.cross(abc).dot(ao) > 0) return edgeAB();
  n = 3;
  if (abc.dot(ao) > 0) {
    d = abc;
  } else {
    s[0] = b;
    s[1] = c;
    d = -abc;
  }
  return false;
}

bool tetrahedronCase(Vec3* s, int& n, Vec3& d) {
  const Vec3 a = s[3], b = s[2], c = s[1], e = s[0];
  const Vec3 ao = -a;
  // Outward normal of face (a, p, q), away from the fourth point r.
  auto outward = [&](const Vec3& p, const Vec3& q, const Vec3& r) {
    Vec3 nrm = (p - a).cross(q - a);
    if (nrm.dot(r - a) > 0) nrm = -nrm;
    return nrm;
  };
  auto face = [&](const Vec3& p, const Vec3& q) {
    s[0] = q;
    s[1] = p;
    s[2] = a;
    n = 3;
    return triangleCase(s, n, d);
  };
  if (outward(b, c, e).dot(ao) > 0) return face(b, c);
  if (outward(c, e, b).dot(ao) > 0) return face(c, e);
  if (outward(e, b, c).dot(ao) > 0) return face(e, b);
  return true;
}

}  // namespace

bool gjkMayIntersect(const ConvexSupport& a, const Iso3& Xa, int& hintA, const ConvexSupport& b, const Iso3& Xb,
                     int& hintB, int maxIterations) {
  const Mat3 RaT = Xa.linear().transpose(), RbT = Xb.linear().transpose();
  // Support of the Minkowski difference A - B along d (world frame).
  auto supportAB = [&](const Vec3& d) -> Vec3 {
    return (Xa * a.support(RaT * d, hintA)) - (Xb * b.support(-(RbT * d), hintB));
  };
  // The proof of separation: sup over A - B of x . d below zero, by more than rounding (the
  // points are within metres of the origin: 1e-10 m along the unit direction).
  auto separates = [](const Vec3& w, const Vec3& d) { return w.dot(d) < -1e-10 * d.norm(); };
  // First direction: from A's centre to B's (A - B lies around cA - cB, so a separating d
  // points the other way).
  Vec3 d = Xb * b.center() - Xa * a.center();
  if (!(d.squaredNorm() > 1e-24)) d = Vec3::UnitX();
  Vec3 s[4];
  int n = 1;
  s[0] = supportAB(d);
  if (separates(s[0], d)) return false;
  d = -s[0];
  for (int it = 0; it < maxIterations; ++it) {
    if (!(d.squaredNorm() > 1e-40)) return true;  // the origin is on the simplex: touching
    const Vec3 w = supportAB(d);
    if (separates(w, d)) return false;
    s[n++] = w;
    const bool enclosed = n == 2 ? lineCase(s, n, d) : n == 3 ? triangleCase(s, n, d) : tetrahedronCase(s, n, d);
    if (enclosed) return true;
  }
  return true;
}

}  // namespace acyclic
