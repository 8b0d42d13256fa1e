#pragma once
// CoinOR CLP backends (private).
//
// Primal (the reference, EquilibriumBackend::Clp): LP (10) in the form
//   max b0  s.t.  G delta + b0 (G 1) = w,  delta >= 0   (beta = delta + b0), 6 rows.
// Dual (EquilibriumBackend::ClpDual): LP (11)
//   min w'v  s.t.  G'v >= 0 (m rows),  (G 1)'v = 1,  v in R^6 free.
// With a rank-deficient G (two points, collinear points) (11) has a free direction in
// null(G') along which the objective changes only by rounding, and CLP's b0 drifts along it
// (up to 0.3 N on the shared two-point cases with dual(), 3e-3 N with primal() when w is
// scaled to O(1)). The dual form therefore gets the left null space N of G: rows N'v = 0 pin
// the free direction, and |N'w| > tolerance is reported as LP (10) infeasible beforehand.
//
// The model is (re)loaded with ClpModel::loadProblem from column-ordered arrays held here:
// Debian 12's CLP 1.17.6 throws CoinError ("Bad new rownum") from addRows(CoinBuild&), so
// that API must not be used (test_clp_backend.cpp solves many problems of changing sizes on
// one workspace, which is the pattern that triggers it).
#include <memory>
#include <vector>

#include "acyclic/core/types.hpp"
#include "acyclic/equilibrium/static_equilibrium.hpp"

class ClpSimplex;

namespace acyclic::detail {

class ClpDual {
 public:
  ClpDual();
  ~ClpDual();

  /// LP (10) status (already translated from the dual's), its b0 and the (11) solution v.
  /// robust = false solves LP (9) as a zero-objective primal feasibility problem.
  EquilibriumStatus solve(const Mat6X& G, const Vec6& g1, const Vec6& w, bool robust, bool dualForm = false,
                          const Mat6X* leftNull = nullptr);
  double b0() const { return b0_; }
  const Vec6& dual() const { return v_; }
  int iterations() const { return iterations_; }
  /// beta of (10): from the columns (primal form) or the row duals of (11) (dual form).
  template <typename Out>
  void primal(Out&& beta) const {
    for (int j = 0; j < m_; ++j) beta[j] = beta_[j];
  }

 private:
  /// Loads the column-major LP held in start_ .. rowUp_ (columns x rows) and runs CLP's primal
  /// simplex. @return false when CLP throws (a numerical failure).
  bool runPrimal(int columns, int rows);
  EquilibriumStatus solveFeasibility(const Mat6X& G, const Vec6& w);
  EquilibriumStatus solvePrimal(const Mat6X& G, const Vec6& g1, const Vec6& w);
  EquilibriumStatus solveDual(const Mat6X& G, const Vec6& g1, const Vec6& w, const Mat6X* leftNull);

  std::unique_ptr<ClpSimplex> model_;
  std::vector<int> start_, index_;
  std::vector<double> value_, colLo_, colUp_, obj_, rowLo_, rowUp_, beta_;
  Vec6 v_ = Vec6::Zero();
  double b0_ = 0.0;
  int m_ = 0, iterations_ = 0;
};

}  // namespace acyclic::detail
