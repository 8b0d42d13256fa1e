#pragma once
/// @file
/// Robust static equilibrium (Tonneau et al. 2018, Sec. VI).
///
/// With G the 6 x m generator matrix of a ContactSet and w = D c + d the wrench the contacts
/// must provide to hold the COM c still (w = [-m g; m g x c], gravity g, mass m):
///  - LP (9), static equilibrium:  exists beta >= 0 with G beta = w;
///  - LP (10), robustness:         b0 = max over beta of min_j beta_j  s.t.  G beta = w;
///  - LP (11), its dual:           b0 = min w'v  s.t.  G'v >= 0, (G 1)'v = 1   (v in R^6).
///
/// Units and sign: generators are unit force directions, so beta_j and b0 are forces in
/// newtons. b0 > 0: robust equilibrium (every generator can carry b0 N more than needed);
/// b0 = 0: on the boundary; b0 < 0: not in equilibrium, some generator would have to pull
/// with |b0| N. The peer-compatible robustness r = k b0 (N, ContactSet::robustnessFactor, 1.6
/// for mu = 0.5 and 4 generators) is what the paper's thresholds (2, 10, 20) apply to.
#include <limits>
#include <memory>
#include <string>

#include "acyclic/core/error.hpp"
#include "acyclic/core/types.hpp"
#include "acyclic/equilibrium/contact_set.hpp"

namespace acyclic {

/// LP solvers. All three return b0 and both the primal beta of (10) and the dual v of (11).
///  - Dense: a dense two-phase primal simplex on LP (10) written for this 6-row problem (its
///    final basis also gives v of (11)); the default, fastest by the benchmark.
///  - Clp: CoinOR CLP on the primal LP (10); the reference the dense solver is tested against.
///  - ClpDual: CoinOR CLP on the dual LP (11) (the paper's and hpp-rbprm's form). For a
///    rank-deficient G (2 points, collinear points) (11) has a free direction in null(G'), along
///    which CLP drifts (b0 off by up to 0.3 N); it is pinned with extra rows N'v = 0, and
///    |N'w| > 0 is reported as Infeasible beforehand (docs/equilibrium.md).
enum class EquilibriumBackend { Dense, Clp, ClpDual };

/// Outcome of LP (10).
enum class EquilibriumStatus {
  Optimal,          ///< b0 finite; equilibrium iff b0 >= 0.
  Infeasible,       ///< G beta = w has no solution at all (no contacts, 2 points with the COM off
                    ///< their vertical plane, ...): not in equilibrium, b0 = -inf.
  Unbounded,        ///< b0 = +inf: the generators positively span a subspace containing w with
                    ///< internal forces of any size (e.g. opposing contacts): in equilibrium.
  NumericalFailure  ///< the solver gave up (iteration limit, CLP error); not in equilibrium.
};

const char* toString(EquilibriumStatus status);
const char* toString(EquilibriumBackend backend);
/// "dense", "clp" or "clp_dual". @throws InputError (field "backend") otherwise.
EquilibriumBackend backendFromString(const std::string& name);

/// One query: where the COM is and what pulls on it.
struct EquilibriumRequest {
  Vec3 com = Vec3::Zero();               ///< centre of mass, world frame (m)
  double mass = 1.0;                     ///< kg, > 0
  Vec3 gravity = Vec3(0.0, 0.0, -9.81);  ///< m/s^2, world frame, non-zero
  EquilibriumBackend backend = EquilibriumBackend::Dense;
  bool wantPrimal = false;  ///< fill EquilibriumResult::beta (m values, N)
};

struct EquilibriumResult {
  EquilibriumStatus status = EquilibriumStatus::Infeasible;
  double b0 = -std::numeric_limits<double>::infinity();          ///< N; see the file comment
  double robustness = -std::numeric_limits<double>::infinity();  ///< r = k b0 (N), peer-compatible
  bool equilibrium = false;                                      ///< status Optimal and b0 >= 0, or Unbounded
  VecX beta;                 ///< primal generator coefficients (N), when asked and Optimal
  Vec6 dual = Vec6::Zero();  ///< v of LP (11), wrench about the world origin, when Optimal
  int iterations = 0;        ///< simplex pivots (dense backend) or CLP iterations
};

/// Preallocated solver workspace for one ContactSet (the "data" of a model/data pair): build
/// it once per stance, then query many COM positions; repeated queries allocate nothing
/// (as long as `result` is reused, also when the primal beta is asked for).
/// Not thread-safe: one StaticEquilibrium per thread.
class StaticEquilibrium {
 public:
  StaticEquilibrium();
  explicit StaticEquilibrium(const ContactSet& contacts);
  ~StaticEquilibrium();
  StaticEquilibrium(StaticEquilibrium&&) noexcept;
  StaticEquilibrium& operator=(StaticEquilibrium&&) noexcept;

  /// Replaces the contacts (computes G, resizes the workspaces only when they grow).
  void setContacts(const ContactSet& contacts);

  /// Robustness b0, LP (10)/(11). @throws InputError for a non-finite com/gravity, a mass
  /// <= 0 or a zero gravity.
  void solve(const EquilibriumRequest& request, EquilibriumResult& result);
  EquilibriumResult solve(const EquilibriumRequest& request);

  /// Static equilibrium feasibility, LP (9): exists beta >= 0 with G beta = w.
  bool checkStaticEquilibrium(const EquilibriumRequest& request);

  /// G (6 x m, about the world origin) of the current contacts.
  const Mat6X& generators() const;
  /// w = D c + d for a request (6, world origin).
  static Vec6 requiredWrench(const EquilibriumRequest& request);
  /// k of r = k b0 for the current contacts.
  double robustnessFactor() const;
  int numGenerators() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The planner's test (paper Sec. VI thresholds 2, 10, 20): true iff the configuration is
/// in equilibrium and the peer-compatible robustness r = k b0 (newtons) is >= threshold.
/// The thresholds of the paper's scenarios were applied to r, not to b0.
bool robustEnough(const EquilibriumResult& result, double threshold);

}  // namespace acyclic
