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
inline EqCase randomCase(Rng& rng, const std::string& group, double mu = 0.5) {
  EqCase e;
  e.group = group;
  e.mu = mu;
  auto tiltedNormal = [&](double maxDeg) {
    const double a = rng.uniform(0, maxDeg * M_PI / 180.0), phi = rng.uniform(0, 2 * M_PI);
    return Vec3(std::sin(a) * std::cos(phi), std::sin(a) * std::sin(phi), std::cos(a));
  };
  Vec3 lo(1e9, 1e9, 0), hi(-1e9, -1e9, 0);
  auto grow = [&](const Vec3& p) { lo = lo.cwiseMin(p), hi = hi.cwiseMax(p); };
  if (group.rfind("point", 0) == 0) {
    const int np = group.back() - '0';
    e.mass = 90;
    const Vec3 feet[4] = {{0.45, -0.2, 0}, {-0.45, -0.2, 0}, {0.45, 0.2, 0}, {-0.45, 0.2, 0}};
    for (int i = 0; i < np; ++i) {
      const Vec3 p = feet[i] + Vec3(rng.uniform(-0.08, 0.08), rng.uniform(-0.08, 0.08), rng.uniform(-0.05, 0.05));
      e.p.push_back(p);
      e.n.push_back(tiltedNormal(40));
      grow(p);
    }
  } else {
    e.mass = 58;
    for (int f = 0; f < 2; ++f) {
      const Vec3 c(rng.uniform(-0.15, 0.15), (f ? 0.1 : -0.1) + rng.uniform(-0.05, 0.05), rng.uniform(-0.05, 0.05));
      const Vec3 n = tiltedNormal(25);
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

}  // namespace acyclic::testing
