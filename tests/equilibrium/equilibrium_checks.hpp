#pragma once
// gtest checks shared by the equilibrium tests: the tolerance two backends' b0 must agree
// within, and an independent certificate of one answer of LP (10).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "acyclic/equilibrium/static_equilibrium.hpp"

namespace acyclic::testing {

/// How far two backends' b0 (N) may differ, around a reference b0 (N).
inline double b0Tolerance(double reference) { return 1e-6 * std::abs(reference) + 1e-6; }

/// Certifies an Optimal answer (solved with wantPrimal): the primal beta satisfies G beta = w
/// and beta >= b0, the dual v of LP (11) satisfies G'v >= 0, (G 1)'v = 1 and w'v = b0 (weak
/// duality: together they prove b0 optimal). Tolerances 1e-8 relative to 1 + |w|_inf.
inline void certify(const StaticEquilibrium& eq, const EquilibriumRequest& req, const EquilibriumResult& res,
                    const std::string& what) {
  const Mat6X& G = eq.generators();
  const Vec6 w = StaticEquilibrium::requiredWrench(req);
  ASSERT_EQ(res.beta.size(), G.cols()) << what;
  const double scale = 1.0 + w.cwiseAbs().maxCoeff();
  EXPECT_LE((G * res.beta - w).cwiseAbs().maxCoeff(), 1e-8 * scale) << what;
  EXPECT_GE(res.beta.minCoeff(), res.b0 - 1e-8 * scale) << what;
  EXPECT_GE((G.transpose() * res.dual).minCoeff(), -1e-8) << what;
  EXPECT_NEAR(G.rowwise().sum().dot(res.dual), 1.0, 1e-8) << what;
  EXPECT_NEAR(w.dot(res.dual), res.b0, 1e-8 * scale) << what;
}

}  // namespace acyclic::testing
