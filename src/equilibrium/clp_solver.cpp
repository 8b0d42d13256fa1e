#include "clp_solver.hpp"

#include <ClpSimplex.hpp>
#include <CoinError.hpp>

namespace acyclic::detail {

ClpDual::ClpDual() : model_(std::make_unique<ClpSimplex>()) {
  model_->setLogLevel(0);
  // No CLP scaling: the LP is scaled already (unit force rows, moments about the contacts'
  // centroid, w / (m |g|)). With CLP 1.17.6's default scaling, primal() on LP (10) returned
  // "optimal" but suboptimal b0 (8.38 N -> 6.98 N, test_static_equilibrium DualIsAboutTheWorld
  // Origin) and dual() returned b0 = -1.34 N on the same case. Tolerances 1e-10 (default 1e-7)
  // because w is O(1): 1e-7 of it is up to 1e-4 N of b0, more than the 1e-6 cross-check allows.
  model_->scaling(0);
  model_->setPrimalTolerance(1e-10);
  model_->setDualTolerance(1e-10);
}
ClpDual::~ClpDual() = default;

EquilibriumStatus ClpDual::solve(const Mat6X& G, const Vec6& g1, const Vec6& w, bool robust, bool dualForm,
                                 const Mat6X* leftNull) {
  if (!robust) return solveFeasibility(G, w);
  return dualForm ? solveDual(G, g1, w, leftNull) : solvePrimal(G, g1, w);
}

bool ClpDual::runPrimal(int columns, int rows) {
  try {
    model_->loadProblem(columns, rows, start_.data(), index_.data(), value_.data(), colLo_.data(), colUp_.data(),
                        obj_.data(), rowLo_.data(), rowUp_.data());
    model_->setOptimizationDirection(1.0);  // minimise (the model's default; never changed)
    model_->primal();
  } catch (const CoinError&) {
    return false;
  }
  iterations_ = model_->numberIterations();
  return true;
}

EquilibriumStatus ClpDual::solvePrimal(const Mat6X& G, const Vec6& g1, const Vec6& w) {
  const int m = static_cast<int>(G.cols());
  m_ = m;
  start_.resize(m + 2);
  index_.resize(6 * (m + 1));
  value_.resize(6 * (m + 1));
  for (int j = 0; j <= m; ++j) {
    start_[j] = 6 * j;
    for (int k = 0; k < 6; ++k) {
      index_[6 * j + k] = k;
      value_[6 * j + k] = j < m ? G(k, j) : g1[k];
    }
  }
  start_[m + 1] = 6 * (m + 1);
  colLo_.assign(m + 1, 0.0);
  colUp_.assign(m + 1, COIN_DBL_MAX);
  colLo_[m] = -COIN_DBL_MAX;
  obj_.assign(m + 1, 0.0);
  obj_[m] = -1.0;  // minimise -b0
  rowLo_.assign(w.data(), w.data() + 6);
  rowUp_ = rowLo_;
  if (!runPrimal(m + 1, 6)) return EquilibriumStatus::NumericalFailure;
  if (model_->isProvenOptimal()) {
    const double* x = model_->primalColumnSolution();
    b0_ = x[m];
    beta_.resize(m);
    for (int j = 0; j < m; ++j) beta_[j] = x[j] + b0_;
    // Row duals y of "min -b0": v = -y solves (11).
    const double* y = model_->dualRowSolution();
    for (int k = 0; k < 6; ++k) v_[k] = -y[k];
    return EquilibriumStatus::Optimal;
  }
  if (model_->isProvenPrimalInfeasible()) return EquilibriumStatus::Infeasible;
  if (model_->isProvenDualInfeasible()) return EquilibriumStatus::Unbounded;
  return EquilibriumStatus::NumericalFailure;
}

EquilibriumStatus ClpDual::solveDual(const Mat6X& G, const Vec6& g1, const Vec6& w, const Mat6X* leftNull) {
  const int m = static_cast<int>(G.cols());
  m_ = m;
  const int nn = leftNull ? static_cast<int>(leftNull->cols()) : 0;
  // w outside range(G): (10) infeasible; same tolerance as the dense solver's phase 1.
  if (nn > 0 && (leftNull->transpose() * w).cwiseAbs().sum() > 1e-9 * (1.0 + w.cwiseAbs().sum()))
    return EquilibriumStatus::Infeasible;
  const int rows = m + 1 + nn;
  start_.resize(7);
  index_.resize(6 * rows);
  value_.resize(6 * rows);
  for (int k = 0; k < 6; ++k) {
    start_[k] = k * rows;
    for (int j = 0; j < m; ++j) {
      index_[k * rows + j] = j;
      value_[k * rows + j] = G(k, j);
    }
    index_[k * rows + m] = m;
    value_[k * rows + m] = g1[k];
    for (int i = 0; i < nn; ++i) {
      index_[k * rows + m + 1 + i] = m + 1 + i;
      value_[k * rows + m + 1 + i] = (*leftNull)(k, i);
    }
  }
  start_[6] = 6 * rows;
  colLo_.assign(6, -COIN_DBL_MAX);
  colUp_.assign(6, COIN_DBL_MAX);
  obj_.assign(w.data(), w.data() + 6);
  rowLo_.assign(rows, 0.0);
  rowUp_.assign(rows, COIN_DBL_MAX);
  rowLo_[m] = rowUp_[m] = 1.0;
  for (int i = 0; i < nn; ++i) rowUp_[m + 1 + i] = 0.0;
  if (!runPrimal(6, rows)) return EquilibriumStatus::NumericalFailure;
  if (model_->isProvenOptimal()) {
    b0_ = model_->objectiveValue();
    const double* x = model_->primalColumnSolution();
    for (int k = 0; k < 6; ++k) v_[k] = x[k];
    const double* y = model_->dualRowSolution();
    beta_.resize(m);
    for (int j = 0; j < m; ++j) beta_[j] = y[j] + y[m];
    return EquilibriumStatus::Optimal;
  }
  // The dual of (10) infeasible <=> (10) unbounded (or infeasible); unbounded <=> (10) infeasible.
  if (model_->isProvenPrimalInfeasible()) return EquilibriumStatus::Unbounded;
  if (model_->isProvenDualInfeasible()) return EquilibriumStatus::Infeasible;
  return EquilibriumStatus::NumericalFailure;
}

EquilibriumStatus ClpDual::solveFeasibility(const Mat6X& G, const Vec6& w) {
  // LP (9): beta >= 0, G beta = w, zero objective.
  const int m = static_cast<int>(G.cols());
  start_.resize(m + 1);
  index_.resize(6 * m);
  value_.resize(6 * m);
  for (int j = 0; j < m; ++j) {
    start_[j] = 6 * j;
    for (int k = 0; k < 6; ++k) {
      index_[6 * j + k] = k;
      value_[6 * j + k] = G(k, j);
    }
  }
  start_[m] = 6 * m;
  colLo_.assign(m, 0.0);
  colUp_.assign(m, COIN_DBL_MAX);
  obj_.assign(m, 0.0);
  rowLo_.assign(w.data(), w.data() + 6);
  rowUp_ = rowLo_;
  if (!runPrimal(m, 6)) return EquilibriumStatus::NumericalFailure;
  if (model_->isProvenOptimal()) return EquilibriumStatus::Optimal;
  if (model_->isProvenPrimalInfeasible()) return EquilibriumStatus::Infeasible;
  return EquilibriumStatus::NumericalFailure;
}

}  // namespace acyclic::detail
