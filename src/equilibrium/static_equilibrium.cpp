#include "acyclic/equilibrium/static_equilibrium.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "acyclic/core/error.hpp"
#include "clp_solver.hpp"
#include "dense_simplex.hpp"

namespace acyclic {

const char* toString(EquilibriumStatus status) {
  switch (status) {
    case EquilibriumStatus::Optimal:
      return "optimal";
    case EquilibriumStatus::Infeasible:
      return "infeasible";
    case EquilibriumStatus::Unbounded:
      return "unbounded";
    case EquilibriumStatus::NumericalFailure:
      return "numerical_failure";
  }
  return "unknown";
}

const char* toString(EquilibriumBackend backend) {
  switch (backend) {
    case EquilibriumBackend::Dense:
      return "dense";
    case EquilibriumBackend::Clp:
      return "clp";
    case EquilibriumBackend::ClpDual:
      return "clp_dual";
  }
  return "unknown";
}

EquilibriumBackend backendFromString(const std::string& name) {
  if (name == "dense") return EquilibriumBackend::Dense;
  if (name == "clp") return EquilibriumBackend::Clp;
  if (name == "clp_dual") return EquilibriumBackend::ClpDual;
  throw InputError("", "backend", "expected 'dense', 'clp' or 'clp_dual', got '" + name + "'");
}

// The LPs are solved about the centroid of the contact points, with w divided by m|g|: the
// same LP (a row transformation and a scaling), better conditioned when the stance is far
// from the world origin, and with tolerances relative to the robot's weight.
struct StaticEquilibrium::Impl {
  Mat6X G;     // about the world origin (as documented)
  Mat6X Gloc;  // about `origin`
  Vec6 g1loc = Vec6::Zero();
  Mat6X leftNull;  // orthonormal basis of null(Gloc') (6 x (6 - rank)), for the ClpDual backend
  bool leftNullReady = false;

  void computeLeftNull() {
    // Rank of G from the eigenvalues of G G' (force rows are unit-scale, moments about the centroid).
    Eigen::SelfAdjointEigenSolver<Mat6> eig(Gloc * Gloc.transpose());
    const double top = std::max(eig.eigenvalues().maxCoeff(), 1e-300);
    int nullDim = 0;
    while (nullDim < 6 && eig.eigenvalues()[nullDim] <= 1e-12 * top) ++nullDim;
    leftNull = eig.eigenvectors().leftCols(nullDim);
    // Round-off entries (1e-17) would wreck CLP's matrix scaling.
    leftNull = leftNull.unaryExpr([](double x) { return std::abs(x) < 1e-12 ? 0.0 : x; });
    leftNullReady = true;
  }
  Vec3 origin = Vec3::Zero();
  double k = 0.0;
  detail::DenseSimplex dense;
  std::unique_ptr<detail::ClpDual> clp;  // created on first use
};

StaticEquilibrium::StaticEquilibrium() : impl_(std::make_unique<Impl>()) { impl_->G.resize(6, 0); }
StaticEquilibrium::StaticEquilibrium(const ContactSet& contacts) : StaticEquilibrium() { setContacts(contacts); }
StaticEquilibrium::~StaticEquilibrium() = default;
StaticEquilibrium::StaticEquilibrium(StaticEquilibrium&&) noexcept = default;
StaticEquilibrium& StaticEquilibrium::operator=(StaticEquilibrium&&) noexcept = default;

void StaticEquilibrium::setContacts(const ContactSet& contacts) {
  Impl& d = *impl_;
  d.origin.setZero();
  for (const ContactPoint& c : contacts.points()) d.origin += c.p;
  if (!contacts.empty()) d.origin /= static_cast<double>(contacts.size());
  d.G = contacts.generatorMatrix();
  d.Gloc = contacts.generatorMatrix(d.origin);
  // No contacts: Eigen's vectorised row sum of a 6 x 0 matrix offsets its null data pointer
  // (undefined behaviour, reported by clang's UBSan); the sum of no columns is zero.
  if (d.Gloc.cols() > 0) {
    d.g1loc = d.Gloc.rowwise().sum();
  } else {
    d.g1loc.setZero();
  }
  d.k = contacts.robustnessFactor();
  d.leftNullReady = false;  // computed on the first ClpDual query
  d.dense.reserve(contacts.numGenerators());
}

const Mat6X& StaticEquilibrium::generators() const { return impl_->G; }
double StaticEquilibrium::robustnessFactor() const { return impl_->k; }
int StaticEquilibrium::numGenerators() const { return static_cast<int>(impl_->G.cols()); }

namespace {

void validate(const EquilibriumRequest& r) {
  if (!r.com.allFinite()) throw InputError("", "com", "centre of mass must be 3 finite numbers");
  if (!std::isfinite(r.mass) || r.mass <= 0.0)
    throw InputError("", "mass", "mass must be finite and > 0, got " + std::to_string(r.mass));
  if (!r.gravity.allFinite() || r.gravity.norm() < 1e-9)
    throw InputError("", "gravity", "gravity must be 3 finite numbers, not zero");
}

Vec6 wrenchAbout(const EquilibriumRequest& r, const Vec3& origin) {
  Vec6 w;
  const Vec3 mg = r.mass * r.gravity;
  w.head<3>() = -mg;
  w.tail<3>() = mg.cross(r.com - origin);
  return w;
}

}  // namespace

Vec6 StaticEquilibrium::requiredWrench(const EquilibriumRequest& request) { return wrenchAbout(request, Vec3::Zero()); }

void StaticEquilibrium::solve(const EquilibriumRequest& request, EquilibriumResult& result) {
  validate(request);
  Impl& d = *impl_;
  const int m = static_cast<int>(d.Gloc.cols());
  result.iterations = 0;
  result.dual.setZero();
  const double inf = std::numeric_limits<double>::infinity();
  if (m == 0) {
    result.status = EquilibriumStatus::Infeasible;
  } else {
    const double scale = request.mass * request.gravity.norm();
    const Vec6 w = wrenchAbout(request, d.origin) / scale;
    Vec6 vloc = Vec6::Zero();
    double b0 = 0.0;
    if (request.backend != EquilibriumBackend::Dense) {
      if (!d.clp) d.clp = std::make_unique<detail::ClpDual>();
      if (request.backend == EquilibriumBackend::ClpDual && !d.leftNullReady) d.computeLeftNull();
      result.status =
          d.clp->solve(d.Gloc, d.g1loc, w, true, request.backend == EquilibriumBackend::ClpDual, &d.leftNull);
      result.iterations = d.clp->iterations();
      if (result.status == EquilibriumStatus::Optimal) {
        b0 = d.clp->b0();
        vloc = d.clp->dual();
        if (request.wantPrimal) {
          result.beta.resize(m);
          d.clp->primal(result.beta);
        }
      }
    } else {
      result.status = d.dense.solve(d.Gloc, d.g1loc, w, true);
      result.iterations = d.dense.iterations();
      if (result.status == EquilibriumStatus::Optimal) {
        b0 = d.dense.b0();
        vloc = d.dense.dual();
        if (request.wantPrimal) {
          result.beta.resize(m);
          d.dense.primal(result.beta);
        }
      }
    }
    if (result.status == EquilibriumStatus::Optimal) {
      result.b0 = scale * b0;
      if (request.wantPrimal) result.beta *= scale;
      // v about the world origin: v_force += origin x v_moment (v is invariant to the scaling).
      result.dual.head<3>() = vloc.head<3>() + d.origin.cross(vloc.tail<3>());
      result.dual.tail<3>() = vloc.tail<3>();
    }
  }
  switch (result.status) {
    case EquilibriumStatus::Optimal:
      break;
    case EquilibriumStatus::Unbounded:
      result.b0 = inf;
      break;
    default:
      result.b0 = -inf;
      break;
  }
  if (result.status != EquilibriumStatus::Optimal || !request.wantPrimal) result.beta.resize(0);
  result.robustness = result.status == EquilibriumStatus::Optimal ? d.k * result.b0 : result.b0;
  result.equilibrium = (result.status == EquilibriumStatus::Optimal && result.b0 >= 0.0) ||
                       result.status == EquilibriumStatus::Unbounded;
}

EquilibriumResult StaticEquilibrium::solve(const EquilibriumRequest& request) {
  EquilibriumResult result;
  solve(request, result);
  return result;
}

bool StaticEquilibrium::checkStaticEquilibrium(const EquilibriumRequest& request) {
  validate(request);
  Impl& d = *impl_;
  if (d.Gloc.cols() == 0) return false;
  const Vec6 w = wrenchAbout(request, d.origin) / (request.mass * request.gravity.norm());
  if (request.backend != EquilibriumBackend::Dense) {
    if (!d.clp) d.clp = std::make_unique<detail::ClpDual>();
    return d.clp->solve(d.Gloc, d.g1loc, w, false) == EquilibriumStatus::Optimal;
  }
  return d.dense.solve(d.Gloc, d.g1loc, w, false) == EquilibriumStatus::Optimal;
}

bool robustEnough(const EquilibriumResult& result, double threshold) {
  return result.equilibrium && result.robustness >= threshold;
}

}  // namespace acyclic
