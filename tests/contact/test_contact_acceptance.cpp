// The contact-acceptance rule (contact/contact_acceptance.hpp, docs/contact-generation.md
// "Contact acceptance"): a foot whose geometry is on a body above a fixed sole frame, a shank
// that touches a contact surface inside and outside the contact zone, non-contact obstacles,
// and the one-line diagnostics.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "acyclic/contact/contact_acceptance.hpp"
#include "acyclic/core/se3.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "acyclic/robot/robot_description.hpp"
#include "acyclic/scene/scene.hpp"

namespace acyclic {
namespace {

const RobotDescription& zoneLeg() {
  static const RobotDescription d =
      loadRobotDescription(std::string(ACYCLIC_TEST_DATA_DIR) + "/robots/zone_leg/zone_leg.yaml");
  return d;
}

// A floor whose top face is z = 0, plus the given obstacles.
Scene floorWith(std::vector<Obstacle> extra = {}) {
  Scene s;
  s.add(Obstacle::box("floor", Vec3(4, 4, 0.1), makeIso(Vec3(0, 0, -0.05))));
  for (auto& o : extra) s.add(std::move(o));
  return s;
}

// The sole contact of the standing posture: the sole frame's placement on z = 0.
LimbContact soleContact(const RobotDescription& d, ContactType type, const Vec3& at = Vec3::Zero()) {
  LimbContact c;
  c.limb = 0;
  c.type = type;
  c.halfSize = type == ContactType::Surface ? Eigen::Vector2d(0.1, 0.05) : Eigen::Vector2d::Zero();
  c.X_WC = makeIso(at);
  c.obstacle = 0;
  (void)d;
  return c;
}

TEST(ContactAcceptance, FootGeometryOnTheBodyAboveAFixedSoleFrameIsTheEffector) {
  const RobotDescription& d = zoneLeg();
  // The sole frame carries no geometry: the foot box belongs to the shank's body.
  EXPECT_TRUE(d.collision.geometriesOfFrame(d.model.frameId("sole")).empty());
  EXPECT_EQ(d.limbs[0].effectorBody, d.model.frame(d.model.frameId("foot")).joint);
  const Scene scene = floorWith();
  ContactAcceptance acc(d, scene);
  acc.setConfiguration(d.defaultConfiguration());
  // The leg's geometries (shank cylinder and foot box) are the limb's.
  EXPECT_EQ(acc.limbGeometries(0).size(), 2u);
  Rejection why;
  // In contact: the foot box 0.5 mm into the floor inside the sole rectangle is accepted.
  EXPECT_TRUE(acc.collisionFree(nullptr, {soleContact(d, ContactType::Surface)}, why)) << describe(d, scene, why);
  // Without the contact the same posture collides, and the rejection names the pair.
  EXPECT_FALSE(acc.collisionFree(nullptr, {}, why));
  EXPECT_EQ(why.status, ContactStatus::Collision);
  EXPECT_EQ(why.obstacle, 0);
  EXPECT_EQ(d.collision.geometry(why.geometry).frame, d.model.frameId("foot"));
  const std::string text = describe(d, scene, why);
  EXPECT_NE(text.find("collision: foot"), std::string::npos) << text;
  EXPECT_NE(text.find("'floor' triangle"), std::string::npos) << text;
}

TEST(ContactAcceptance, TouchingOutsideTheSoleZoneIsACollisionNamingThePoint) {
  const RobotDescription& d = zoneLeg();
  const Scene scene = floorWith();
  ContactAcceptance acc(d, scene);
  acc.setConfiguration(d.defaultConfiguration());
  Rejection why;
  // A contact placed 0.3 m away: the foot's real touch points are outside that contact's zone.
  EXPECT_FALSE(acc.collisionFree(nullptr, {soleContact(d, ContactType::Surface, Vec3(0.3, 0, 0))}, why));
  EXPECT_EQ(why.status, ContactStatus::Collision);
  EXPECT_EQ(why.zoneLimb, 0);
  EXPECT_GT(why.outside, 0.05);
  EXPECT_LT(why.outside, 0.3);
  const std::string text = describe(d, scene, why);
  EXPECT_NE(text.find("outside sole's contact zone"), std::string::npos) << text;
}

TEST(ContactAcceptance, ShankTouchingInsideThePointZoneIsAcceptedOutsideRejected) {
  const RobotDescription& d = zoneLeg();
  const Limb& limb = d.limbs[0];
  // Point contact of the same leg at the sole: zone radius 0.08 (zone_leg.yaml) + margin 0.02.
  LimbContact c = soleContact(d, ContactType::Point);
  // A pebble touching the shank cylinder (radius 0.02) 7 cm above the sole: inside the zone.
  {
    const Scene scene = floorWith({Obstacle::box("pebble", Vec3(0.1, 0.1, 0.02), makeIso(Vec3(0.069, 0, 0.06)))});
    ContactAcceptance acc(d, scene);
    acc.setConfiguration(d.defaultConfiguration());
    Rejection why;
    EXPECT_TRUE(acc.collisionFree(nullptr, {c}, why)) << describe(d, scene, why);
  }
  // A post touching the shank 30 cm above the sole: outside the zone, the pair is named.
  {
    const Scene scene = floorWith({Obstacle::box("post", Vec3(0.1, 0.1, 0.1), makeIso(Vec3(0.069, 0, 0.3)))});
    ContactAcceptance acc(d, scene);
    acc.setConfiguration(d.defaultConfiguration());
    Rejection why;
    EXPECT_FALSE(acc.collisionFree(nullptr, {c}, why));
    EXPECT_EQ(why.status, ContactStatus::Collision);
    EXPECT_EQ(d.collision.geometry(why.geometry).frame, d.model.frameId("shank"));
    EXPECT_EQ(scene.obstacle(static_cast<std::size_t>(why.obstacle)).name(), "post");
    EXPECT_NEAR(why.point.z(), 0.3, 0.06);
    EXPECT_NEAR(why.outside, why.point.norm() - limb.contactRadius - limb.zoneMargin, 1e-9);
    const std::string text = describe(d, scene, why);
    EXPECT_NE(text.find("collision: shank"), std::string::npos) << text;
    EXPECT_NE(text.find("with 'post' triangle"), std::string::npos) << text;
    EXPECT_NE(text.find("cm outside sole's contact zone"), std::string::npos) << text;
  }
}

TEST(ContactAcceptance, NonContactObstaclesMayNotBeTouchedEvenInsideTheZone) {
  const RobotDescription& d = zoneLeg();
  Obstacle pebble = Obstacle::box("glass", Vec3(0.1, 0.1, 0.02), makeIso(Vec3(0.069, 0, 0.06)));
  pebble.setContact(false);
  const Scene scene = floorWith({std::move(pebble)});
  ContactAcceptance acc(d, scene);
  acc.setConfiguration(d.defaultConfiguration());
  Rejection why;
  EXPECT_FALSE(acc.collisionFree(nullptr, {soleContact(d, ContactType::Point)}, why));
  EXPECT_EQ(scene.obstacle(static_cast<std::size_t>(why.obstacle)).name(), "glass");
  EXPECT_EQ(why.zoneLimb, -1);
}

TEST(ContactAcceptance, ZoneGeometryIsTheDocumentedBoxAndBall) {
  const RobotDescription& d = zoneLeg();
  Limb limb = d.limbs[0];
  limb.zoneMargin = 0.02;
  limb.contactRadius = 0.05;
  LimbContact s = soleContact(d, ContactType::Surface);
  EXPECT_EQ(outsideContactZone(limb, s, Vec3(0.119, 0.069, 0.019)), 0.0);
  EXPECT_NEAR(outsideContactZone(limb, s, Vec3(0.15, 0, 0)), 0.03, 1e-12);
  EXPECT_NEAR(outsideContactZone(limb, s, Vec3(0, 0, -0.05)), 0.03, 1e-12);
  LimbContact p = soleContact(d, ContactType::Point);
  EXPECT_EQ(outsideContactZone(limb, p, Vec3(0.0, 0.069, 0.0)), 0.0);
  EXPECT_NEAR(outsideContactZone(limb, p, Vec3(0.1, 0.0, 0.0)), 0.03, 1e-12);
}

TEST(ContactAcceptance, EquilibriumAndKinematicDiagnosticsSayWhat) {
  const RobotDescription& d = zoneLeg();
  const Scene scene = floorWith();
  Rejection eq;
  eq.status = ContactStatus::Equilibrium;
  eq.feasible = true;
  eq.robustness = 11.9;
  eq.threshold = 20;
  EXPECT_EQ(describe(d, scene, eq), "not in robust static equilibrium (r = 11.9 N, threshold 20 N)");
  eq.noContact = true;
  EXPECT_EQ(describe(d, scene, eq), "no contact");
  Rejection k;
  k.status = ContactStatus::Kinematic;
  k.positionError = 0.012;
  k.angleError = 0.0;
  k.limitJoint = d.model.jointId("hip");
  EXPECT_EQ(describe(d, scene, k), "kinematic: IK residual 12 mm, 0 deg, joint hip at its limit");
  // A real equilibrium failure: one foot point far from the COM's vertical.
  ContactAcceptance acc(d, scene, [] {
    AcceptanceParameters p;
    p.robustnessThreshold = 1.0;
    return p;
  }());
  acc.setConfiguration(d.defaultConfiguration());
  EquilibriumResult r;
  Rejection why;
  EXPECT_FALSE(acc.inEquilibrium({soleContact(d, ContactType::Point, Vec3(0.5, 0, 0))}, why, r));
  EXPECT_EQ(why.status, ContactStatus::Equilibrium);
  EXPECT_DOUBLE_EQ(why.threshold, 1.0);
  // On the sole rectangle under the COM it stands.
  EXPECT_TRUE(acc.inEquilibrium({soleContact(d, ContactType::Surface)}, why, r)) << describe(d, scene, why);
}

}  // namespace
}  // namespace acyclic
