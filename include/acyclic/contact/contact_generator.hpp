#pragma once
/// @file
/// Contact generation for one limb (paper Sec. V-C, Algorithm 1 GenerateContact and
/// MaintainContact): retrieve the limb's samples within epsilon of the scene
/// (candidate_retrieval.hpp), sort them by the limb's heuristic (heuristic.hpp, ties broken by
/// sample index), project each onto its surface point with the IK (limb_kinematics.hpp) and
/// return the first projected contact that is accepted:
///  1. kinematic: (surface contacts) the sample's contact normal is within maxNormalDeviation of
///     the surface normal, the IK converged (1e-4 m / 1e-3 rad) and the joint limits hold;
///  2. support (surface contacts): the sole's four corners lie on a usable surface within
///     supportTolerance, on triangles whose normal is within supportAngle of the contact normal;
///  3. equilibrium: the whole robot (COM from forward kinematics of the full configuration,
///     total mass) with the other limbs' contacts and the new one is in robust static
///     equilibrium, r = k b0 >= robustnessThreshold (equilibrium module, robustEnough). Before
///     the collision tests: the LP costs microseconds, the mesh tests tens of them, and a
///     candidate must pass both, so the order changes only the reason a rejection is counted
///     under;
///  4. collision: the contact-acceptance rule (contact_acceptance.hpp): the limb free of the rest
///     of the robot, and touching the scene only inside the contact zones of its contacts. The
///     same rule is applied by ContactSequencePlanner and, independently, by verifyPlan.
/// Failures are counted by reason: the paper's Table III (success / kinematic / equilibrium),
/// plus the candidates-less, support and collision reasons.
///
/// A ContactGenerator holds references to the (immutable, shared) robot description, scene
/// and sample databases, and its own scratch: use one per thread.
#include <functional>
#include <memory>
#include <vector>

#include "acyclic/contact/candidate_retrieval.hpp"
#include "acyclic/contact/contact_acceptance.hpp"
#include "acyclic/contact/contact_outcome.hpp"
#include "acyclic/contact/heuristic.hpp"
#include "acyclic/contact/limb_kinematics.hpp"
#include "acyclic/contact/limb_sample_database.hpp"
#include "acyclic/core/error.hpp"
#include "acyclic/equilibrium/contact_set.hpp"
#include "acyclic/equilibrium/static_equilibrium.hpp"
#include "acyclic/reachability/reachability_checker.hpp"
#include "acyclic/robot/robot_description.hpp"
#include "acyclic/scene/robot_scene.hpp"
#include "acyclic/scene/scene.hpp"

namespace acyclic {

struct ContactGeneratorParameters {
  double epsilon = 0.03;    ///< candidate distance to a surface (m)
  IkParameters ik;          ///< tolerances 1e-4 m / 1e-3 rad, bounded iterations
  int maxCandidates = 100;  ///< candidates projected at most per call (best first)
  /// Heuristics whose score ignores the surface (manipulability, reference): blocks of
  /// 8^lazyBlockLevels voxels are ranked before the exact surface test (candidate_retrieval.hpp).
  int lazyBlockLevels = 2;
  /// Surface contacts: a candidate whose sample contact normal deviates more than this from the
  /// surface normal is a kinematic failure without running the IK (rad; such projections mostly
  /// end at the joint limits, see docs/contact-generation.md).
  double maxNormalDeviation = 0.8;
  double supportTolerance = 1e-3;   ///< sole corner to surface distance (m)
  double supportAngle = 0.0872665;  ///< rad (5 deg): corner triangle normal vs contact normal
  double defaultFriction = 0.5;     ///< mu of surfaces without their own
  double robustnessThreshold = 0;   ///< r = k b0 (N) the new state must reach (the problem's threshold)
  int generatorsPerContact = 4;     ///< friction pyramid edges
  EquilibriumBackend backend = EquilibriumBackend::Dense;
  /// Per limb (index of RobotDescription::limbs): the surfaces it may touch, by normal (the
  /// problem's `surface_filters`; the same filter the reachability condition uses). Missing
  /// entries accept every orientation. Independently of it, a limb only touches triangles that
  /// face its root (CandidateRequest::facingLimbRoot).
  std::vector<SurfaceFilter> surfaceFilters;
  /// Geometry hulls shared with the set-up (AcceptanceParameters::hulls); null: none.
  std::shared_ptr<const SamplingHullCache> hulls;
};

/// The acceptance rule's parameters (contact_acceptance.hpp) of these generator parameters.
AcceptanceParameters acceptanceParameters(const ContactGeneratorParameters& parameters);

struct ContactRequest {
  const VecX* configuration = nullptr;                 ///< whole-body q (root + other limbs), size nq
  int limb = -1;                                       ///< the limb to place
  const std::vector<LimbContact>* contacts = nullptr;  ///< the other limbs' active contacts (may be null)
  /// Root position of the previous state: EFORT's motion direction is root(q) - previous.
  bool hasPreviousRoot = false;
  Vec3 previousRoot = Vec3::Zero();
  /// A further test of each candidate the acceptance rule passed (the sequence planner's test of
  /// the whole candidate state and of its transition's motion, P3): false refuses the candidate
  /// (ContactResult::refused) and the next one is tried. Null: none.
  const std::function<bool(const VecX& configuration, const LimbContact& contact)>* alsoAccept = nullptr;
};

struct MaintainRequest {
  const VecX* configuration = nullptr;                 ///< whole-body q with the NEW root, size nq
  const LimbContact* contact = nullptr;                ///< the limb's existing contact to keep
  const std::vector<LimbContact>* contacts = nullptr;  ///< the other limbs' active contacts (may be null)
  /// Also require robust equilibrium with `contacts` and the kept contact (the sequence
  /// planner checks the equilibrium of the whole state instead).
  bool checkEquilibrium = true;
};

struct ContactResult {
  ContactStatus status = ContactStatus::NoCandidates;
  VecX configuration;             ///< success: the request's q with the limb's joints set
  LimbContact contact;            ///< success: the new contact
  int sample = -1;                ///< success: the sample it was projected from
  double b0 = 0;                  ///< success: LP (10) b0 (N)
  double robustness = 0;          ///< success: r = k b0 (N)
  int candidates = 0;             ///< retrieved candidates
  int tried = 0;                  ///< candidates projected
  int refused = 0;                ///< candidates the acceptance rule passed and ContactRequest::alsoAccept refused
  IkResult ik;                    ///< of the last projection
  ContactOutcomeCounts rejected;  ///< per-candidate rejection reasons of this call
  /// Failure: the last rejection of the furthest stage reached (the colliding pair, the IK
  /// residual, the robustness; describe() in contact_acceptance.hpp prints it).
  Rejection why;
};

class ContactGenerator {
 public:
  /// @param databases one per limb of the description (nullptr for limbs without one); they,
  /// the description and the scene must outlive the generator.
  /// @throws InputError naming `limbs[i].heuristic` for an unknown heuristic name.
  ContactGenerator(const RobotDescription& description, const Scene& scene,
                   std::vector<const LimbSampleDatabase*> databases, const ContactGeneratorParameters& parameters = {});
  ~ContactGenerator();

  /// GenerateContact: the first accepted contact of request.limb, or a failure whose status is
  /// the furthest stage a candidate reached. Adds the outcome to counts().
  /// @throws InputError for a missing configuration, a bad limb index or a limb without database.
  void generate(const ContactRequest& request, ContactResult& result);
  /// MaintainContact: re-solves the limb's IK (warm start: its joints in the request) so that its
  /// contact frame keeps the existing placement (position, and orientation for surface
  /// contacts), with the same acceptance tests (support excepted: the placement is unchanged).
  void maintain(const MaintainRequest& request, ContactResult& result);

  /// Replaces the heuristic of a limb (default: the limb's `heuristic` name).
  void setHeuristic(int limb, std::unique_ptr<Heuristic> heuristic);
  const Heuristic& heuristic(int limb) const { return *heuristics_.at(static_cast<std::size_t>(limb)); }
  const ContactGeneratorParameters& parameters() const { return parameters_; }
  /// Outcomes of every generate/maintain call so far.
  const ContactOutcomeCounts& counts() const { return counts_; }

 private:
  struct Scratch;
  bool accept(int limb, const LimbContact& contact, bool checkSupport, bool checkEquilibrium,
              const std::vector<LimbContact>* others, Rejection& why, ContactResult& result);
  const RobotDescription& description_;
  const Scene& scene_;
  std::vector<const LimbSampleDatabase*> databases_;
  ContactGeneratorParameters parameters_;
  std::vector<std::unique_ptr<Heuristic>> heuristics_;
  std::unique_ptr<Scratch> s_;
  ContactOutcomeCounts counts_;
};

}  // namespace acyclic
