#pragma once
/// @file
/// Heuristics ranking the candidate samples of a limb (paper Sec. V-C and Appendix B), chosen
/// per limb by name (Limb::heuristic, from the robot description or the problem):
///  - `manipulability`: h_w = sqrt(det(J J^T)) (Appendix B, eq. 15), J the 3 x n Jacobian of the
///    contact point POSITION with respect to the limb's joints (precomputed per sample);
///  - `efort`: h = [rho^T (J J^T) rho]^(-1/2) * (mu n^T rho) (Appendix B, eq. 14; SCENARIOS.md),
///    the force transmission ratio along rho weighted by how well the contact can push along rho,
///    with rho = -d, d the ACTUAL local motion direction of the root (from the previous to the
///    current root position; not a fixed (0, 0, 1)), n the candidate surface's outward normal
///    and mu its friction. With no motion (d = 0) rho = n: the transmission along the normal;
///  - `reference`: closeness to the reference posture, -|q_sample - q_ref|^2 over the limb joints.
/// Higher scores are better. Vectors in the context are in the limb-root frame L, as the
/// database's J J^T.
#include <memory>
#include <string>
#include <vector>

#include "acyclic/contact/limb_sample_database.hpp"
#include "acyclic/core/error.hpp"

namespace acyclic {

/// What a score may depend on besides the sample (limb-root frame L).
struct HeuristicContext {
  Vec3 motion = Vec3::Zero();   ///< unit direction of the root's motion d (L), zero if none
  Vec3 normal = Vec3::UnitZ();  ///< candidate surface outward normal n (L)
  double mu = 0.5;              ///< candidate surface friction
};

class Heuristic {
 public:
  virtual ~Heuristic() = default;
  virtual const char* name() const = 0;
  /// Score of sample i of db in context (higher is better).
  virtual double score(const LimbSampleDatabase& db, int sample, const HeuristicContext& context) const = 0;
  /// False when the score ignores the context (the candidate's surface and the motion): the
  /// contact generator then ranks samples before their exact surface test (lazy retrieval).
  virtual bool usesContext() const { return true; }
};

class ManipulabilityHeuristic : public Heuristic {
 public:
  const char* name() const override { return "manipulability"; }
  double score(const LimbSampleDatabase& db, int sample, const HeuristicContext& context) const override;
  bool usesContext() const override { return false; }
};

class EfortHeuristic : public Heuristic {
 public:
  const char* name() const override { return "efort"; }
  double score(const LimbSampleDatabase& db, int sample, const HeuristicContext& context) const override;
};

class ReferencePostureHeuristic : public Heuristic {
 public:
  /// @param reference the reference posture's limb joint values (LimbSampleDatabase::jointCount()).
  explicit ReferencePostureHeuristic(LimbVector reference) : reference_(std::move(reference)) {}
  const char* name() const override { return "reference"; }
  double score(const LimbSampleDatabase& db, int sample, const HeuristicContext& context) const override;
  bool usesContext() const override { return false; }

 private:
  LimbVector reference_;
};

/// "manipulability", "efort", "reference".
const std::vector<std::string>& heuristicNames();

/// The heuristic called `name` for a limb; `referenceLimbJoints` feeds `reference`.
/// @throws InputError(file, field, "unknown heuristic 'X', expected one of: manipulability,
/// efort, reference").
std::unique_ptr<Heuristic> makeHeuristic(const std::string& name, const LimbVector& referenceLimbJoints,
                                         const std::string& file = "", const std::string& field = "heuristic");
/// Whether `name` is one of heuristicNames(), for the loaders (a robot description's limb
/// `heuristic` and a problem's `heuristics` are names the contact layer chooses from).
/// @throws InputError(file, field, ...) with makeHeuristic's message otherwise.
void checkHeuristicName(const std::string& name, const std::string& file = "", const std::string& field = "heuristic");

}  // namespace acyclic
