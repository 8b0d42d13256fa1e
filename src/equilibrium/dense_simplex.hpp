#pragma once
// Dense two-phase primal simplex for the 6-row LPs of the equilibrium module (private).
//
// LP (10) in the "LP2" form   max b0  s.t.  G delta + b0 (G 1) = w,  delta >= 0,  b0 free
// (beta = delta + b0 1), with b0 split as b0p - b0m. Phase 1 minimises the sum of 6
// artificials; LP (9) is phase 1 alone without the b0 columns. The whole tableau is 8 rows
// (6 constraints, phase-1 and phase-2 reduced costs) by m + 8 + 1 columns, column-major, so a
// pivot is one rank-1 update over contiguous 8-double columns.
//
// Tolerances (the caller scales w to O(1) and G has unit force rows): reduced costs and pivots
// below 1e-10 are zero; phase 1 accepts an L1 infeasibility <= 1e-9 (relative to m|g|), which is what makes
// the rank-5 two-point supports with the COM in their vertical plane (up to rounding) feasible,
// as CLP's own tolerances do. Anti-cycling: Dantzig's rule, switched to Bland's rule after 12
// consecutive degenerate pivots; at most 50 + 10 (m + 8) pivots.
//
// Pivot quality: a pivot below kPivotQuality of its column's largest entry is taken only when
// every improving column has one (avoidPoorPivot, which explains why). The tableau is then
// rebuilt from G, w and the basis (refactor) once the basis is well-conditioned again, and
// before the end of a phase. Until then the reduced-cost tolerance grows with |B^-1|.
#include <Eigen/Core>
#include <vector>

#include "acyclic/core/types.hpp"
#include "acyclic/equilibrium/static_equilibrium.hpp"

namespace acyclic::detail {

class DenseSimplex {
 public:
  static constexpr double kPivotTol = 1e-10;
  static constexpr double kCostTol = 1e-10;
  static constexpr double kFeasTol = 1e-9;
  static constexpr double kPivotQuality = 1e-4;
  static constexpr double kRounding = 1e-14;

  /// Makes room for m generators (allocates only when m grows).
  void reserve(int m);

  /// Solves LP (10) (robust = true) or LP (9) (robust = false, phase 1 only) for the 6 x m
  /// matrix G, g1 = G 1 and the right-hand side w (referenced until the call returns).
  EquilibriumStatus solve(const Mat6X& G, const Vec6& g1, const Vec6& w, bool robust);

  /// b0 of the last Optimal LP (10) solve, in the units of w.
  double b0() const { return b0_; }
  int iterations() const { return iterations_; }
  /// beta = delta + b0 (m values) of the last Optimal solve.
  template <typename Out>
  void primal(Out&& beta) const {
    beta.setConstant(b0_);
    for (int i = 0; i < 6; ++i)
      if (basis_[i] < m_) beta[basis_[i]] += T_(i, rhs_);
  }
  /// v of LP (11) for the last Optimal LP (10) solve (same frame as G's rows).
  Vec6 dual() const;

 private:
  void start(const Mat6X& G, const Vec6& g1, const Vec6& w);
  void pivot(int r, int e);
  // Returns entering column or -1; `limit` = number of candidate columns, `costRow` 6 or 7.
  int chooseEntering(int limit, int costRow, bool bland) const;
  // Returns the leaving row or -1 (e is a ray).
  int chooseLeaving(int e, bool bland) const;
  double quality(int r, int e) const;  // |pivot| / max |column e|
  bool poorPivot(int r, int e) const;  // quality(r, e) < kPivotQuality
  // Pivot (r, e) is poor: tries the other improving columns, and takes the best poor pivot
  // (noisy_) only when all of them have one. r = -1 on return: e is a ray.
  void avoidPoorPivot(int limit, int costRow, bool bland, int& e, int& r);
  bool iterate(int limit, int costRow, int maxIter);  // false at the iteration limit
  void driveOutArtificials();
  Vec6 column(int j) const;   // column j of the sign-flipped constraint matrix
  void refactor();            // T from G, g1, w and the basis
  void afterPivot();          // clamps; updateConditioning when noisy
  void updateConditioning();  // refactor once well-conditioned, else cost tolerance from |B^-1|

  Eigen::Matrix<double, 8, Eigen::Dynamic> T_;
  Eigen::Matrix<double, 8, 1> col_;
  std::vector<char> basic_;  // 1 basic, 2 set aside by avoidPoorPivot, 0 otherwise
  int basis_[6] = {0, 0, 0, 0, 0, 0};
  bool dead_[6] = {false, false, false, false, false, false};
  double sign_[6] = {1, 1, 1, 1, 1, 1};
  int m_ = 0, rhs_ = 0, iterations_ = 0, maxIter_ = 0;
  double b0_ = 0.0;
  bool unbounded_ = false;
  bool noisy_ = false;  // a poor pivot since the last refactor in a well-conditioned basis
  bool fresh_ = false;  // no pivot since the last refactor
  double costTol_ = kCostTol;
  const Mat6X* G_ = nullptr;
  const Vec6* g1_ = nullptr;
  const Vec6* w_ = nullptr;
};

}  // namespace acyclic::detail
