#pragma once
/// @file
/// Contact sets and their linearised friction cones (Tonneau et al. 2018, Sec. VI): the
/// generator matrix G of LP (9)-(11). Each contact point gets `generatorsPerContact` unit
/// force directions u_j; G has one column [u_j; p x u_j] (world frame, about the world
/// origin) per generator, so G beta is the contact wrench for generator coefficients beta (N).
#include <vector>

#include "acyclic/core/error.hpp"
#include "acyclic/core/types.hpp"

namespace acyclic {

/// One contact point (world frame): position (m), unit inward normal, friction coefficient.
struct ContactPoint {
  Vec3 p = Vec3::Zero();
  Vec3 n = Vec3::UnitZ();
  double mu = 0.5;
};

/// The contacts of one stance, the immutable "model" of an equilibrium query.
///
/// Friction pyramid (same convention as hpp-centroidal-dynamics, so that b0 is comparable):
/// tangents t1 = n x e_y (or n x e_x when n is almost parallel to e_y), t2 = n x t1, both
/// normalised; generator j (0 <= j < k) is u_j = normalise(n + mu (sin a_j t1 + cos a_j t2)),
/// a_j = pi/4 + 2 pi j / k. For k = 4 these are the four n +- mu t (t = (t1 +- t2)/sqrt 2)
/// of the paper, normalised to unit length.
class ContactSet {
 public:
  /// @param generatorsPerContact number of pyramid edges per contact point, >= 3 (default 4).
  /// @throws InputError when generatorsPerContact < 3 or > 64.
  explicit ContactSet(int generatorsPerContact = 4);

  /// Adds a point contact. `n` is normalised (it need not be unit length).
  /// @throws InputError (field "p", "n" or "mu") for non-finite values, |n| < 1e-9, mu <= 0 or not finite.
  void addPoint(const Vec3& p, const Vec3& n, double mu);

  /// Adds a surface contact (a foot sole) as its 4 corner points. X_WC is the placement of the
  /// contact frame C in the world: its origin is the centre of the sole, its z axis the
  /// contact normal (pointing into the robot), the sole spans [-halfX, halfX] x [-halfY, halfY]
  /// in C's xy plane.
  /// @throws InputError for non-finite placement, a non-orthonormal rotation, half sizes <= 0
  /// or not finite, or a bad mu.
  void addSurface(const Iso3& X_WC, double halfX, double halfY, double mu);

  void clear() { contacts_.clear(); }

  int generatorsPerContact() const { return generatorsPerContact_; }
  const std::vector<ContactPoint>& points() const { return contacts_; }
  std::size_t size() const { return contacts_.size(); }
  bool empty() const { return contacts_.empty(); }
  /// Number of generators m = size() * generatorsPerContact() (the columns of G).
  int numGenerators() const { return static_cast<int>(contacts_.size()) * generatorsPerContact_; }

  /// The unit generator directions of contact `i` (3 x k, world frame).
  Mat3X generatorDirections(std::size_t i) const;

  /// The 6 x m generator matrix G, columns [u; (p - origin) x u]: the wrench about `origin`.
  Mat6X generatorMatrix(const Vec3& origin = Vec3::Zero()) const;

  /// Factor k of the peer's robustness r = k b0 (newtons): k = cg mu / (1 + mu^2), the
  /// distance from the sum of one contact's unit generators to the pyramid's faces when
  /// b0 = 1 (hpp-centroidal-dynamics, "b0 to e_max"). 1.6 for mu = 0.5 and 4 generators.
  /// With several friction coefficients the smallest k over the contacts is returned
  /// (conservative). 0 when empty.
  double robustnessFactor() const;

 private:
  int generatorsPerContact_;
  std::vector<ContactPoint> contacts_;
};

/// The factor k = cg mu / (1 + mu^2) for one friction coefficient and cg generators.
inline double robustnessFactor(double mu, int generatorsPerContact) {
  return generatorsPerContact * mu / (1.0 + mu * mu);
}

}  // namespace acyclic
