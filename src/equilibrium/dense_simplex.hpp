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
// below 1e-10 are zero; phase 1 accepts an L1 infeasibility <= 1e-9 (relative to m|g|), which
// is what makes the rank-5 two-point supports with the COM in their vertical plane (up to
// rounding) feasible, as CLP's own tolerances do. Anti-cycling: Dantzig's rule, switched to
// Bland's rule after 12 consecutive degenerate pivots; at most 50 + 10 (m + 8) pivots.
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

  /// Makes room for m generators (allocates only when m grows).
  void reserve(int m);

  /// Solves LP (10) (robust = true) or LP (9) (robust = false, phase 1 only) for the 6 x m
  /// matrix G, g1 = G 1 and the right-hand side w.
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
  void pivot(int r, int e);
  // Returns entering column or -1; `limit` = number of candidate columns, `costRow` 6 or 7.
  int chooseEntering(int limit, int costRow, bool bland) const;
  int chooseLeaving(int e, bool bland) const;
  bool iterate(int limit, int costRow, int maxIter);  // false on unbounded

  Eigen::Matrix<double, 8, Eigen::Dynamic> T_;
  Eigen::Matrix<double, 8, 1> col_;
  std::vector<char> basic_;
  int basis_[6] = {0, 0, 0, 0, 0, 0};
  bool dead_[6] = {false, false, false, false, false, false};
  double sign_[6] = {1, 1, 1, 1, 1, 1};
  int m_ = 0, rhs_ = 0, iterations_ = 0, maxIter_ = 0;
  double b0_ = 0.0;
  bool unbounded_ = false;
};

}  // namespace acyclic::detail
