#pragma once
// Test/benchmark helpers: the shared reference cases (../shared/equilibrium/cases.json) and
// seeded random stances in the same groups (quadruped 1-4 points, humanoid soles +- hand).
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "acyclic/core/rng.hpp"
#include "acyclic/core/se3.hpp"
#include "acyclic/equilibrium/contact_set.hpp"
#include "acyclic/equilibrium/static_equilibrium.hpp"
#include "support/external_data.hpp"

namespace acyclic::testing {

struct EqCase {
  int id = 0;
  std::string group;
  double mass = 0, mu = 0;
  Vec3 gravity = Vec3(0, 0, -9.81);
  int generators = 4;
  std::vector<Vec3> p, n;
  Vec3 com = Vec3::Zero();
  // Reference answers (shared cases only).
  std::string clpStatus;
  double clpRobustness = 0;  // r (N) when clpStatus == OPTIMAL
  bool equilibriumLp = false;

  ContactSet contacts() const {
    ContactSet cs(generators);
    for (std::size_t i = 0; i < p.size(); ++i) cs.addPoint(p[i], n[i], mu);
    return cs;
  }
  EquilibriumRequest request(EquilibriumBackend backend = EquilibriumBackend::Dense) const {
    EquilibriumRequest r;
    r.com = com, r.mass = mass, r.gravity = gravity, r.backend = backend;
    return r;
  }
};

/// The peer's reference cases, equilibrium/cases.json under ACYCLIC_EXTERNAL_DATA
/// (support/external_data.hpp). Empty when absent.
inline std::string sharedCasesPath() { return externalFile("equilibrium/cases.json"); }

inline Vec3 vec3(const nlohmann::json& j) {
  return Vec3(j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>());
}

inline std::vector<EqCase> loadSharedCases(const std::string& path) {
  std::ifstream in(path);
  const auto doc = nlohmann::json::parse(in);
  std::vector<EqCase> out;
  for (const auto& c : doc.at("cases")) {
    EqCase e;
    e.id = c.at("id").get<int>();
    e.group = c.at("group").get<std::string>();
    e.mass = c.at("mass").get<double>();
    e.mu = c.at("mu").get<double>();
    e.gravity = vec3(c.at("gravity"));
    e.generators = c.at("generators_per_contact").get<int>();
    for (const auto& k : c.at("contacts")) {
      e.p.push_back(vec3(k.at("p")));
      e.n.push_back(vec3(k.at("n")));
    }
    e.com = vec3(c.at("com"));
    const auto& clp = c.at("results").at("clp_LP");
    e.clpStatus = clp.at("status").get<std::string>();
    if (!clp.at("robustness").is_null()) e.clpRobustness = clp.at("robustness").get<double>();
    e.equilibriumLp = c.at("equilibrium_lp").get<bool>();
    out.push_back(std::move(e));
  }
  return out;
}

/// A random stance. group: "point1".."point4" (90 kg quadruped feet, normals within 40 deg
/// of vertical), "hum_feet" (58 kg, two 0.24 x 0.14 soles), "hum_hand" (+ a hand on a wall).
/// The COM is above the feet, sometimes outside their hull, so both verdicts occur.
/// A unit normal tilted from +z by up to maxDeg degrees, in a uniformly random direction.
inline Vec3 tiltedNormal(Rng& rng, double maxDeg) {
  const double a = rng.uniform(0, maxDeg * M_PI / 180.0), phi = rng.uniform(0, 2 * M_PI);
  return Vec3(std::sin(a) * std::cos(phi), std::sin(a) * std::sin(phi), std::cos(a));
}

inline EqCase randomCase(Rng& rng, const std::string& group, double mu = 0.5) {
  EqCase e;
  e.group = group;
  e.mu = mu;
  Vec3 lo(1e9, 1e9, 0), hi(-1e9, -1e9, 0);
  auto grow = [&](const Vec3& p) { lo = lo.cwiseMin(p), hi = hi.cwiseMax(p); };
  if (group.rfind("point", 0) == 0) {
    const int np = group.back() - '0';
    e.mass = 90;
    const Vec3 feet[4] = {{0.45, -0.2, 0}, {-0.45, -0.2, 0}, {0.45, 0.2, 0}, {-0.45, 0.2, 0}};
    for (int i = 0; i < np; ++i) {
      const Vec3 p = feet[i] + Vec3(rng.uniform(-0.08, 0.08), rng.uniform(-0.08, 0.08), rng.uniform(-0.05, 0.05));
      e.p.push_back(p);
      e.n.push_back(tiltedNormal(rng, 40));
      grow(p);
    }
  } else {
    e.mass = 58;
    for (int f = 0; f < 2; ++f) {
      const Vec3 c(rng.uniform(-0.15, 0.15), (f ? 0.1 : -0.1) + rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05));
      const Vec3 n = tiltedNormal(rng, 25);
      const Quat q =
          Quat::FromTwoVectors(Vec3::UnitZ(), n) * Quat(Eigen::AngleAxisd(rng.uniform(-0.5, 0.5), Vec3::UnitZ()));
      ContactSet tmp;
      tmp.addSurface(makeIso(c, q), 0.12, 0.07, mu);
      for (const auto& cp : tmp.points()) e.p.push_back(cp.p), e.n.push_back(cp.n), grow(cp.p);
    }
    if (group == "hum_hand") {
      e.p.push_back(Vec3(rng.uniform(0.3, 0.5), rng.uniform(-0.3, 0.3), rng.uniform(0.8, 1.2)));
      e.n.push_back((Vec3(-1, 0, 0) + 0.3 * Vec3(rng.normal(), rng.normal(), rng.normal())).normalized());
    }
  }
  const double margin = 0.1;
  e.com = Vec3(rng.uniform(lo.x() - margin, hi.x() + margin), rng.uniform(lo.y() - margin, hi.y() + margin),
               rng.uniform(0.5, 0.9));
  if (rng.uniform() < 0.4) {
    // COM above a convex combination of the contacts (in their vertical plane for 2 points,
    // right above the point for 1).
    Vec3 c = Vec3::Zero();
    double sum = 0;
    for (const auto& p : e.p) {
      const double wgt = rng.uniform();
      c += wgt * p, sum += wgt;
    }
    c /= sum;
    e.com.head<2>() = c.head<2>();
  }
  return e;
}

inline const std::vector<std::string>& randomGroups() {
  static const std::vector<std::string> g = {"point1", "point2", "point3", "point4", "hum_feet", "hum_hand"};
  return g;
}

/// A legged stance on uneven terrain, the footholds that randomCase does not produce: 2 to 4
/// point feet (hull order) on up to 3 terrain patches, often sharing one. A patch is flat
/// (normal exactly +z), tilted up to 35 deg about a world axis, or tilted up to 35 deg in any
/// direction; half the feet add mesh rounding to the normal (1e-9 .. 1e-6). mu in [0.3, 1],
/// 30-120 kg. The COM is 0.3-0.9 m above the feet, over a point inside their hull (on their
/// segment for 2 feet), near an edge of the hull (up to 5 cm on either side) or anywhere in
/// their xy box +- 0.2 m.
inline EqCase terrainStanceCase(Rng& rng) {
  EqCase e;
  e.group = "terrain";
  e.mass = rng.uniform(30, 120);
  e.mu = rng.uniform(0.3, 1.0);
  Vec3 patches[3];
  for (Vec3& n : patches) {
    const double kind = rng.uniform(), a = rng.uniform(-35, 35) * M_PI / 180.0;
    if (kind < 0.3) {
      n = Vec3::UnitZ();
    } else if (kind < 0.65) {
      n = rng.uniform() < 0.5 ? Vec3(std::sin(a), 0, std::cos(a)) : Vec3(0, std::sin(a), std::cos(a));
    } else {
      n = tiltedNormal(rng, 35);
    }
  }
  const int np = 2 + static_cast<int>(rng.index(3));
  const Vec3 corners[4] = {{0.4, 0.3, 0}, {0.4, -0.3, 0}, {-0.4, -0.3, 0}, {-0.4, 0.3, 0}};
  const Mat3 yaw = Eigen::AngleAxisd(rng.uniform(-M_PI, M_PI), Vec3::UnitZ()).toRotationMatrix();
  const int first = static_cast<int>(rng.index(4));
  Vec3 lo(1e9, 1e9, 1e9), hi(-1e9, -1e9, -1e9);
  for (int i = 0; i < np; ++i) {
    const Vec3 offset(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), rng.uniform(0, 0.25));
    const Vec3 p = yaw * corners[(first + i) % 4] + offset;
    Vec3 n = patches[rng.index(3)];
    if (rng.uniform() < 0.5) n += std::pow(10.0, rng.uniform(-9, -6)) * Vec3(rng.normal(), rng.normal(), rng.normal());
    e.p.push_back(p);
    e.n.push_back(n.normalized());
    lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  }
  const double where = rng.uniform();
  if (where < 0.35 && np == 2) {
    e.com = e.p[0] + rng.uniform() * (e.p[1] - e.p[0]);
  } else if (where < 0.35) {
    Vec3 c = Vec3::Zero();
    double sum = 0;
    for (const Vec3& p : e.p) {
      const double wgt = rng.uniform();
      c += wgt * p, sum += wgt;
    }
    e.com = c / sum;
  } else if (where < 0.75) {
    const int k = static_cast<int>(rng.index(np));
    const Vec3 a = e.p[k], b = e.p[(k + 1) % np];
    const Vec3 across = Vec3::UnitZ().cross(b - a).normalized();
    const double off = (np == 2 && rng.uniform() < 0.5) ? 0.0 : rng.uniform(-0.05, 0.05);
    e.com = a + rng.uniform() * (b - a) + off * across;
  } else {
    e.com = Vec3(rng.uniform(lo.x() - 0.2, hi.x() + 0.2), rng.uniform(lo.y() - 0.2, hi.y() + 0.2), 0);
  }
  e.com.z() = 0.5 * (lo.z() + hi.z()) + rng.uniform(0.3, 0.9);
  return e;
}

}  // namespace acyclic::testing
