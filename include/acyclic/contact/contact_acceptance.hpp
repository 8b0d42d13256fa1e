#pragma once
/// @file
/// The contact-acceptance rule, in one place (paper Algorithm 1: a configuration is kept when
/// it is collision-free and in robust static equilibrium). Used by the contact generator
/// (GenerateContact), MaintainContact and the sequence planner's state check; verifyPlan
/// re-implements the same documented rule independently (docs/contact-generation.md,
/// "Contact acceptance").
///
/// The rule for a configuration q with active contacts C:
///  - support (surface contacts, when asked): the sole's four corners lie on contact surfaces
///    within supportTolerance, on triangles whose normal is within supportAngle of the contact's;
///  - self-collision: no pair of the collision model's self-collision pairs intersects;
///  - scene: a geometry of a limb k in contact (the bodies below its root joint, plus its
///    `contact_links`) may touch contact surfaces only at points inside k's contact zone (the
///    sole rectangle grown by the limb's zoneMargin and within zoneMargin of the surface plane,
///    or the ball of radius contactRadius + zoneMargin about a point contact); every other
///    geometry, and every geometry against a non-contact obstacle, touches nothing;
///  - equilibrium: r = k b0 >= robustnessThreshold with the contacts of C (LP (11)).
/// A rejection names its first reason with the pair, the residual or the robustness
/// (Rejection, describe()).
///
/// One ContactAcceptance per thread: it holds the kinematics and collision scratch.
#include <memory>
#include <string>
#include <vector>

#include "acyclic/contact/contact_outcome.hpp"
#include "acyclic/core/error.hpp"
#include "acyclic/equilibrium/contact_set.hpp"
#include "acyclic/equilibrium/static_equilibrium.hpp"
#include "acyclic/robot/robot_description.hpp"
#include "acyclic/scene/scene.hpp"

namespace acyclic {

class SamplingHullCache;  // acyclic/reachability/limb_self_collision.hpp

/// An active contact of a limb (world frame).
struct LimbContact {
  int limb = -1;                          ///< index in RobotDescription::limbs
  ContactType type = ContactType::Point;  ///< as the limb's
  Iso3 X_WC = Iso3::Identity();           ///< contact frame: origin on the surface, z = outward surface normal
  Eigen::Vector2d halfSize = Eigen::Vector2d::Zero();  ///< sole half sizes along C's x, y (surface)
  double mu = 0.5;                                     ///< friction of the touched surface
  int obstacle = -1, triangle = -1;                    ///< touched obstacle (Scene index) and triangle
  Vec3 position() const { return X_WC.translation(); }
  Vec3 normal() const { return X_WC.linear().col(2); }
};

/// Adds a limb contact to an equilibrium contact set (a point, or the sole's 4 corners).
void addToContactSet(const LimbContact& contact, ContactSet& set);

/// Why a configuration (or a contact candidate) was rejected: the first failed test and what
/// failed. Plain data (no allocation); describe() turns it into one line.
struct Rejection {
  ContactStatus status = ContactStatus::Success;
  // collision
  int geometry = -1;          ///< robot geometry that collides
  int otherGeometry = -1;     ///< self-collision: the other geometry; -1 for the scene
  int obstacle = -1;          ///< scene: obstacle index
  int triangle = -1;          ///< scene: obstacle triangle
  Vec3 point = Vec3::Zero();  ///< scene, zone limbs: the contact point outside the zone (W)
  int zoneLimb = -1;          ///< scene: the limb whose contact zone applied, -1 for none
  double outside = 0;         ///< scene, zone limbs: distance of the point from the zone (m)
  // kinematic
  double positionError = 0, angleError = 0;  ///< IK residual (m, rad)
  int limitJoint = -1;                       ///< a joint of the limb at its limit (model joint id), -1 none
  double normalDeviation = -1;               ///< rad; >= 0 when the candidate was refused for its orientation
  // unsupported
  int corner = -1;  ///< sole corner (0-3) without support
  // equilibrium
  double robustness = 0, threshold = 0;  ///< r = k b0 measured vs required (N)
  bool feasible = false;                 ///< the LP found an equilibrium at all
  bool noContact = false;                ///< no contact: equilibrium impossible
};

/// One line for a rejection, e.g. "collision: LF_ADAPTER (lf_lowerleg) with 'rubble' triangle
/// 360 at (1.2, 0.3, 0.1), 4.2 cm outside lf's contact zone".
std::string describe(const RobotDescription& robot, const Scene& scene, const Rejection& rejection);

struct AcceptanceParameters {
  double supportTolerance = 1e-3;   ///< sole corner to surface distance (m)
  double supportAngle = 0.0872665;  ///< rad (5 deg)
  double robustnessThreshold = 0;   ///< N
  int generatorsPerContact = 4;
  EquilibriumBackend backend = EquilibriumBackend::Dense;
  /// Contact points examined per (zone geometry, scene) query; a geometry with more contacts
  /// than this is rejected (its contacts are not all known).
  int maxZoneContacts = 512;
  /// Convex hulls / supports of the robot's geometries (reachability/limb_self_collision.hpp):
  /// self-collision pairs whose hulls GJK proves apart skip the exact test. Null: every pair is
  /// tested exactly (same answers, slower).
  std::shared_ptr<const SamplingHullCache> hulls;
};

/// Is point p_W inside the contact zone of `contact` for `limb`? @return the distance outside
/// (0 inside).
double outsideContactZone(const Limb& limb, const LimbContact& contact, const Vec3& p_W);

class ContactAcceptance {
 public:
  ContactAcceptance(const RobotDescription& robot, const Scene& scene, const AcceptanceParameters& parameters = {});
  ~ContactAcceptance();
  ContactAcceptance(ContactAcceptance&&) noexcept;

  /// Places the robot at q (forward kinematics and collision objects); every test below is of
  /// this configuration.
  void setConfiguration(const VecX& q);
  const RobotData& kinematics() const;
  /// Whole-body COM of the current configuration (W).
  Vec3 centerOfMass();

  /// Support of a surface contact (the sole's corners); point contacts always pass.
  bool supported(const LimbContact& contact, Rejection& why);
  /// Self-collision and scene collision of `geometries` (nullptr: every geometry) under the
  /// contact-zone rule of `contacts`.
  bool collisionFree(const std::vector<int>* geometries, const std::vector<LimbContact>& contacts, Rejection& why);
  /// Robust static equilibrium of the robot at the current configuration on `contacts`.
  bool inEquilibrium(const std::vector<LimbContact>& contacts, Rejection& why, EquilibriumResult& result);

  /// Geometries of limb k (its subtree and contact links), sorted.
  const std::vector<int>& limbGeometries(int limb) const;
  const AcceptanceParameters& parameters() const { return parameters_; }

 private:
  struct Scratch;
  const RobotDescription* robot_;
  const Scene* scene_;
  AcceptanceParameters parameters_;
  std::unique_ptr<Scratch> s_;
};

}  // namespace acyclic
