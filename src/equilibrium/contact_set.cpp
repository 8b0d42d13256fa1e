#include "acyclic/equilibrium/contact_set.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "acyclic/core/error.hpp"

namespace acyclic {
namespace {

bool finite(const Vec3& v) { return v.allFinite(); }

void checkMu(double mu) {
  if (!std::isfinite(mu) || mu <= 0.0)
    throw InputError("", "mu", "friction coefficient must be finite and > 0, got " + std::to_string(mu));
}

}  // namespace

ContactSet::ContactSet(int generatorsPerContact) : generatorsPerContact_(generatorsPerContact) {
  if (generatorsPerContact < 3 || generatorsPerContact > 64)
    throw InputError("", "generators_per_contact",
                     "expected an integer in [3, 64], got " + std::to_string(generatorsPerContact));
}

void ContactSet::addPoint(const Vec3& p, const Vec3& n, double mu) {
  if (!finite(p)) throw InputError("", "p", "contact point must be 3 finite numbers");
  if (!finite(n)) throw InputError("", "n", "contact normal must be 3 finite numbers");
  const double norm = n.norm();
  if (norm < 1e-9) throw InputError("", "n", "contact normal has zero length");
  checkMu(mu);
  contacts_.push_back(ContactPoint{p, n / norm, mu});
}

void ContactSet::addSurface(const Iso3& X_WC, double halfX, double halfY, double mu) {
  const Mat3 R = X_WC.linear();
  if (!R.allFinite() || !X_WC.translation().allFinite())
    throw InputError("", "placement", "surface placement must be finite");
  if ((R.transpose() * R - Mat3::Identity()).cwiseAbs().maxCoeff() > 1e-6 || R.determinant() < 0.0)
    throw InputError("", "placement", "surface placement rotation is not a rotation matrix");
  if (!std::isfinite(halfX) || !std::isfinite(halfY) || halfX <= 0.0 || halfY <= 0.0)
    throw InputError("", "half_size", "sole half sizes must be finite and > 0");
  checkMu(mu);
  const Vec3 n = R.col(2);
  const double sx[4] = {1, 1, -1, -1}, sy[4] = {1, -1, -1, 1};
  for (int i = 0; i < 4; ++i) addPoint(X_WC * Vec3(sx[i] * halfX, sy[i] * halfY, 0.0), n, mu);
}

Mat3X ContactSet::generatorDirections(std::size_t i) const {
  const ContactPoint& c = contacts_.at(i);
  const Vec3& n = c.n;
  // Tangent basis of hpp-centroidal-dynamics (computeGenerators), so that b0 matches its LP.
  Vec3 t1 = n.cross(Vec3::UnitY());
  if (t1.norm() < 1e-5) t1 = n.cross(Vec3::UnitX());
  Vec3 t2 = n.cross(t1);
  t1.normalize();
  t2.normalize();
  const int k = generatorsPerContact_;
  Mat3X U(3, k);
  for (int j = 0; j < k; ++j) {
    const double a = M_PI / 4.0 + 2.0 * M_PI * j / k;
    U.col(j) = (n + c.mu * (std::sin(a) * t1 + std::cos(a) * t2)).normalized();
  }
  return U;
}

Mat6X ContactSet::generatorMatrix(const Vec3& origin) const {
  const int k = generatorsPerContact_;
  Mat6X G(6, numGenerators());
  for (std::size_t i = 0; i < contacts_.size(); ++i) {
    const Mat3X U = generatorDirections(i);
    const Vec3 r = contacts_[i].p - origin;
    for (int j = 0; j < k; ++j) {
      G.block<3, 1>(0, i * k + j) = U.col(j);
      G.block<3, 1>(3, i * k + j) = r.cross(U.col(j));
    }
  }
  return G;
}

double ContactSet::robustnessFactor() const {
  if (contacts_.empty()) return 0.0;
  double k = std::numeric_limits<double>::infinity();
  for (const ContactPoint& c : contacts_) k = std::min(k, acyclic::robustnessFactor(c.mu, generatorsPerContact_));
  return k;
}

}  // namespace acyclic
