#include "dense_simplex.hpp"

#include <cmath>

namespace acyclic::detail {

void DenseSimplex::reserve(int m) {
  const int cols = m + 8 + 1;
  if (T_.cols() < cols) T_.resize(8, cols);
  if (static_cast<int>(basic_.size()) < cols) basic_.resize(cols);
}

void DenseSimplex::pivot(int r, int e) {
  const int n = rhs_ + 1;
  auto T = T_.leftCols(n);
  const double inv = 1.0 / T(r, e);
  T.row(r) *= inv;
  col_ = T.col(e);
  col_(r) = 0.0;
  T.noalias() -= col_ * T.row(r);
  T(r, e) = 1.0;
  basic_[basis_[r]] = 0;
  basic_[e] = 1;
  basis_[r] = e;
  ++iterations_;
}

int DenseSimplex::chooseEntering(int limit, int costRow, bool bland) const {
  int best = -1;
  double bestCost = -kCostTol;
  for (int j = 0; j < limit; ++j) {
    if (basic_[j]) continue;
    const double d = T_(costRow, j);
    if (d < bestCost) {
      best = j;
      if (bland) return j;
      bestCost = d;
    }
  }
  return best;
}

int DenseSimplex::chooseLeaving(int e, bool bland) const {
  int best = -1;
  double bestRatio = 0.0, bestPivot = 0.0;
  for (int i = 0; i < 6; ++i) {
    if (dead_[i]) continue;
    const double a = T_(i, e);
    if (a <= kPivotTol) continue;
    const double ratio = T_(i, rhs_) / a;
    if (best < 0 || ratio < bestRatio - 1e-13) {
      best = i, bestRatio = ratio, bestPivot = a;
    } else if (ratio <= bestRatio + 1e-13) {
      // Tie: Bland takes the smallest basic index, otherwise the largest pivot is stabler.
      if (bland ? basis_[i] < basis_[best] : a > bestPivot)
        best = i, bestRatio = std::min(ratio, bestRatio), bestPivot = a;
    }
  }
  return best;
}

bool DenseSimplex::iterate(int limit, int costRow, int maxIter) {
  int degenerate = 0;
  while (iterations_ < maxIter) {
    const bool bland = degenerate >= 12;
    const int e = chooseEntering(limit, costRow, bland);
    if (e < 0) return true;
    const int r = chooseLeaving(e, bland);
    if (r < 0) {
      unbounded_ = true;
      return true;
    }
    degenerate = (T_(r, rhs_) <= 1e-14) ? degenerate + 1 : 0;
    pivot(r, e);
    // Keep the basic values non-negative against rounding.
    for (int i = 0; i < 6; ++i)
      if (T_(i, rhs_) < 0.0) T_(i, rhs_) = 0.0;
  }
  return false;
}

EquilibriumStatus DenseSimplex::solve(const Mat6X& G, const Vec6& g1, const Vec6& w, bool robust) {
  const int m = static_cast<int>(G.cols());
  reserve(m);
  m_ = m;
  const int b0p = m, b0m = m + 1, art = m + 2;
  rhs_ = m + 8;
  iterations_ = 0;
  unbounded_ = false;
  maxIter_ = 50 + 10 * (m + 8);
  auto T = T_.leftCols(rhs_ + 1);
  for (int i = 0; i < 6; ++i) {
    sign_[i] = w[i] < 0.0 ? -1.0 : 1.0;
    dead_[i] = false;
  }
  const Vec6 s = Eigen::Map<const Vec6>(sign_);
  T.block(0, 0, 6, m) = s.asDiagonal() * G;
  T.block<6, 1>(0, b0p) = s.cwiseProduct(g1);
  T.block<6, 1>(0, b0m) = -s.cwiseProduct(g1);
  T.block<6, 6>(0, art).setIdentity();
  T.block<6, 1>(0, rhs_) = w.cwiseAbs();
  // Phase-1 reduced costs: c = 1 on the artificials, which are basic.
  T.row(6).head(art) = -T.block(0, 0, 6, art).colwise().sum();
  T.row(6).segment<6>(art).setZero();
  T(6, rhs_) = -T.block<6, 1>(0, rhs_).sum();
  // Phase-2 reduced costs: minimise -b0 = b0m - b0p.
  T.row(7).setZero();
  T(7, b0p) = -1.0;
  T(7, b0m) = 1.0;
  std::fill(basic_.begin(), basic_.begin() + rhs_ + 1, 0);
  for (int i = 0; i < 6; ++i) {
    basis_[i] = art + i;
    basic_[art + i] = 1;
  }

  const int phase1Limit = robust ? art : m;
  if (!iterate(phase1Limit, 6, maxIter_) || unbounded_) return EquilibriumStatus::NumericalFailure;
  if (-T_(6, rhs_) > kFeasTol * (1.0 + w.cwiseAbs().sum())) return EquilibriumStatus::Infeasible;
  if (!robust) return EquilibriumStatus::Optimal;

  // Drive the remaining (zero-valued) artificials out; rows where that is impossible are
  // redundant (rank-deficient G: 1 or 2 contacts, collinear points) and are ignored.
  for (int i = 0; i < 6; ++i) {
    if (basis_[i] < art) continue;
    int e = -1;
    double best = 1e-9;
    for (int j = 0; j < art; ++j)
      if (!basic_[j] && std::abs(T_(i, j)) > best) best = std::abs(T_(i, j)), e = j;
    if (e < 0) {
      dead_[i] = true;
      continue;
    }
    pivot(i, e);
    for (int k = 0; k < 6; ++k)
      if (T_(k, rhs_) < 0.0) T_(k, rhs_) = 0.0;
  }

  if (!iterate(art, 7, maxIter_)) return EquilibriumStatus::NumericalFailure;
  if (unbounded_) return EquilibriumStatus::Unbounded;
  b0_ = 0.0;
  for (int i = 0; i < 6; ++i) {
    if (basis_[i] == b0p) b0_ += T_(i, rhs_);
    if (basis_[i] == b0m) b0_ -= T_(i, rhs_);
  }
  return EquilibriumStatus::Optimal;
}

Vec6 DenseSimplex::dual() const {
  // Reduced cost of artificial i in the phase-2 row is -y_i (y: duals of the sign-flipped
  // rows for "min -b0"); v = -S y is the dual (11) of the original rows.
  Vec6 v;
  for (int i = 0; i < 6; ++i) v[i] = sign_[i] * T_(7, m_ + 2 + i);
  return v;
}

}  // namespace acyclic::detail
