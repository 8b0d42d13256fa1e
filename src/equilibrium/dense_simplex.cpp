#include "dense_simplex.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace acyclic::detail {

void DenseSimplex::reserve(int m) {
  const int cols = m + 8 + 1;
  if (T_.cols() < cols) T_.resize(8, cols);
  if (static_cast<int>(basic_.size()) < cols) basic_.resize(cols);
}

void DenseSimplex::pivot(int r, int e) {
  const int n = rhs_ + 1;
  const double inv = 1.0 / T_(r, e);
  col_ = T_.col(e);
  col_(r) = 0.0;
  // Row r scaled by 1 / pivot and the rank-1 update, in one pass over the columns.
  for (int j = 0; j < n; ++j) {
    const double f = T_(r, j) * inv;
    T_.col(j) -= f * col_;
    T_(r, j) = f;
  }
  T_(r, e) = 1.0;
  basic_[basis_[r]] = 0;
  basic_[e] = 1;
  basis_[r] = e;
  ++iterations_;
}

int DenseSimplex::chooseEntering(int limit, int costRow, bool bland) const {
  int best = -1;
  double bestCost = -costTol_;
  for (int j = 0; j < limit; ++j) {
    if (basic_[j]) continue;  // basic, or set aside for this pivot (avoidPoorPivot)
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

// Dead rows hold only rounding, so they need not be left out of the column's largest entry.
double DenseSimplex::quality(int r, int e) const { return T_(r, e) / T_.col(e).head<6>().cwiseAbs().maxCoeff(); }

bool DenseSimplex::poorPivot(int r, int e) const {
  return T_(r, e) < kPivotQuality * T_.col(e).head<6>().cwiseAbs().maxCoeff();
}

// The ratio test alone takes any pivot above kPivotTol, and at the degenerate vertices of
// LP (10) (w has exact zeros: no horizontal force, no vertical moment under vertical gravity)
// a ratio of 0 wins whatever its pivot. With flat ground up to rounding or axis-aligned
// slopes, the entries of those rows are of the size of the normals' rounding (1e-9 .. 1e-7):
// pivoting on one multiplies the tableau by up to 1e9, rounding noise then passes the absolute
// pivot and reduced-cost tolerances, further pivots are taken on noise, and the clamp of
// negative basic values hides the infeasibility that results (b0 = +396 N for a COM outside
// its support, "unbounded" phase 1s, NaN). So an entering column whose pivot is poor (below
// kPivotQuality of the column's largest entry) is set aside and the next improving column
// is tried; only when all of them are poor is the best of them taken, and the tableau is then
// rebuilt from G (refactor) once the basis is well-conditioned again, and before optimality
// or unboundedness is believed.
void DenseSimplex::avoidPoorPivot(int limit, int costRow, bool bland, int& e, int& r) {
  int poorE = e, poorR = r;
  double poorQuality = quality(r, e);
  basic_[e] = 2;  // set aside: chooseEntering skips it
  for (;;) {
    const int j = chooseEntering(limit, costRow, bland);
    if (j < 0) break;
    const int i = chooseLeaving(j, bland);
    const double q = i < 0 ? 1.0 : quality(i, j);
    if (q >= kPivotQuality) {
      poorE = j, poorR = i, poorQuality = q;
      break;
    }
    if (q > poorQuality) poorE = j, poorR = i, poorQuality = q;
    basic_[j] = 2;
  }
  for (int j = 0; j < limit; ++j)
    if (basic_[j] == 2) basic_[j] = 0;
  e = poorE, r = poorR;
  if (poorQuality < kPivotQuality) noisy_ = true;
}

Vec6 DenseSimplex::column(int j) const {
  Vec6 a = Vec6::Zero();
  if (j >= m_ + 2) {
    a[j - m_ - 2] = 1.0;  // artificial: a unit column of the sign-flipped rows
    return a;
  }
  a = j < m_ ? Vec6(G_->col(j)) : j == m_ ? *g1_ : Vec6(-*g1_);
  return a.cwiseProduct(Eigen::Map<const Vec6>(sign_));
}

void DenseSimplex::refactor() {
  Mat6 B;
  for (int i = 0; i < 6; ++i) B.col(i) = column(basis_[i]);
  const Mat6 Binv = Eigen::PartialPivLU<Mat6>(B).inverse();
  const Mat6 M = Binv * Eigen::Map<const Vec6>(sign_).asDiagonal();
  const int art = m_ + 2;
  auto T = T_.leftCols(rhs_ + 1);
  T.topLeftCorner(6, m_).noalias() = M.lazyProduct(*G_);
  T.block<6, 1>(0, m_).noalias() = M * *g1_;
  T.block<6, 1>(0, m_ + 1) = -T.block<6, 1>(0, m_);
  T.block<6, 6>(0, art) = Binv;
  T.block<6, 1>(0, rhs_) = (M * *w_).cwiseMax(0.0);
  for (int i = 0; i < 6; ++i) {
    T.col(basis_[i]).head<6>().setZero();
    T(i, basis_[i]) = 1.0;
  }
  // Reduced costs c - c_B' T: phase 1 (c = 1 on the artificials), phase 2 (c = -1, 1 on b0p, b0m).
  T.row(6).setZero();
  T.row(6).segment<6>(art).setOnes();
  T.row(7).setZero();
  T(7, m_) = -1.0;
  T(7, m_ + 1) = 1.0;
  for (int i = 0; i < 6; ++i) {
    const int j = basis_[i];
    if (j >= art) T.row(6) -= T.row(i);
    if (j == m_) T.row(7) += T.row(i);
    if (j == m_ + 1) T.row(7) -= T.row(i);
  }
  fresh_ = true;
  updateConditioning();
}

void DenseSimplex::afterPivot() {
  fresh_ = false;
  // Keep the basic values non-negative against rounding.
  for (int i = 0; i < 6; ++i)
    if (T_(i, rhs_) < 0.0) T_(i, rhs_) = 0.0;
  if (noisy_) updateConditioning();
}

void DenseSimplex::updateConditioning() {
  // The artificial columns hold B^-1; with unit-scale columns of B its size is the condition.
  const double growth = T_.block<6, 6>(0, m_ + 2).cwiseAbs().maxCoeff();
  if (growth * kPivotQuality > 1.0) {
    // Reduced costs are known to about 1e-14 |B^-1| here (rounding of sums of O(1) terms
    // amplified by B^-1): below that a "negative" one is noise.
    costTol_ = kCostTol + kRounding * growth;
  } else if (!fresh_) {
    refactor();  // well-conditioned again: drop the rounding amplified by the poor pivots
  } else {
    noisy_ = false;
    costTol_ = kCostTol;
  }
}

bool DenseSimplex::iterate(int limit, int costRow, int maxIter) {
  int degenerate = 0;
  while (iterations_ < maxIter) {
    const bool bland = degenerate >= 12;
    int e = chooseEntering(limit, costRow, bland);
    int r = e < 0 ? -1 : chooseLeaving(e, bland);
    if (r >= 0 && poorPivot(r, e)) avoidPoorPivot(limit, costRow, bland, e, r);
    if (e < 0 || r < 0) {
      if (noisy_ && !fresh_) {
        refactor();
        continue;
      }
      unbounded_ = e >= 0;
      return true;
    }
    degenerate = (T_(r, rhs_) <= 1e-14) ? degenerate + 1 : 0;
    pivot(r, e);
    afterPivot();
  }
  return false;
}

void DenseSimplex::start(const Mat6X& G, const Vec6& g1, const Vec6& w) {
  const int m = static_cast<int>(G.cols());
  reserve(m);
  m_ = m;
  const int b0p = m, b0m = m + 1, art = m + 2;
  rhs_ = m + 8;
  G_ = &G, g1_ = &g1, w_ = &w;
  noisy_ = fresh_ = false;
  costTol_ = kCostTol;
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
}

void DenseSimplex::driveOutArtificials() {
  // Drive the remaining (zero-valued) artificials out; rows where that is impossible are
  // redundant (rank-deficient G: 1 or 2 contacts, collinear points) and are ignored.
  const int art = m_ + 2;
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
    if (best < kPivotQuality * T_.col(e).head<6>().cwiseAbs().maxCoeff()) noisy_ = true;
    pivot(i, e);
    afterPivot();
  }
}

EquilibriumStatus DenseSimplex::solve(const Mat6X& G, const Vec6& g1, const Vec6& w, bool robust) {
  start(G, g1, w);
  const int b0p = m_, b0m = m_ + 1, art = m_ + 2;
  const int phase1Limit = robust ? art : m_;
  if (!iterate(phase1Limit, 6, maxIter_) || unbounded_) return EquilibriumStatus::NumericalFailure;
  if (-T_(6, rhs_) > kFeasTol * (1.0 + w.cwiseAbs().sum())) return EquilibriumStatus::Infeasible;
  if (!robust) return EquilibriumStatus::Optimal;
  driveOutArtificials();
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
