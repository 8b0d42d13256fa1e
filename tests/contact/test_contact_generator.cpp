// Contact generation: generated contacts lie on the scene (1 mm), normals aligned (1 deg), sole
// corners supported, acceptance tests and failure reasons, MaintainContact.
#include <gtest/gtest.h>

#include "acyclic/contact/contact_generator.hpp"
#include "acyclic/core/error.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "contact/contact_test_utils.hpp"

using namespace acyclic;

namespace {

constexpr double kDeg = 3.14159265358979323846 / 180.0;

// Checks a successful result against the scene with the robot module's FK (independently of
// the contact frame the generator reports).
void expectOnScene(const RobotDescription& d, const Scene& scene, const ContactResult& r, int limbIndex) {
  ASSERT_EQ(r.status, ContactStatus::Success);
  const Limb& limb = d.limbs[static_cast<std::size_t>(limbIndex)];
  EXPECT_TRUE(withinLimits(d.model, r.configuration));
  RobotData data(d.model);
  forwardKinematics(d.model, data, r.configuration);
  LimbChain chain(d.model, limb);
  const Iso3 X_WC = data.X_WF[static_cast<std::size_t>(limb.effectorFrame)] * chain.X_EC();
  NearestPointRequest req;
  req.filter.contactOnly = true;
  NearestPointResult np;
  SceneQueryData sq;
  ASSERT_TRUE(nearestSurfacePoint(scene, X_WC.translation(), req, np, sq));
  EXPECT_LE(np.distance, 1e-3);
  EXPECT_LE((X_WC.translation() - r.contact.position()).norm(), 1e-3);
  const Vec3 triangleNormal = scene.obstacle(static_cast<std::size_t>(r.contact.obstacle))
                                  .worldNormals()[static_cast<std::size_t>(r.contact.triangle)];
  EXPECT_GE(r.contact.normal().dot(triangleNormal), std::cos(1e-6));
  if (limb.contactType == ContactType::Surface) {
    EXPECT_GE(X_WC.linear().col(2).dot(triangleNormal), std::cos(1 * kDeg));
    for (int c = 0; c < 4; ++c) {
      const Vec3 corner =
          X_WC * Vec3((c & 1 ? 1 : -1) * 0.5 * limb.soleSize.x(), (c & 2 ? 1 : -1) * 0.5 * limb.soleSize.y(), 0);
      ASSERT_TRUE(nearestSurfacePoint(scene, corner, req, np, sq));
      EXPECT_LE(np.distance, 1e-3) << "corner " << c;
    }
  }
}

}  // namespace

// HRP-2 on the first stair, its left foot in contact: the request that places the right foot.
struct RightFootOnAStair : ::testing::Test {
  const RobotDescription& d = test::hrp2();
  const Scene scene = test::stairsScene();
  ContactGenerator gen{d, scene, test::databases(d)};
  const VecX q = test::hrp2OnStep();
  const int rleg = d.limbIndex("rleg"), lleg = d.limbIndex("lleg");
  const std::vector<LimbContact> stance{test::contactAt(d, lleg, q)};
  ContactRequest req = test::placeLimb(q, rleg, stance);
};

TEST_F(RightFootOnAStair, Hrp2FootOnAStair) {
  req.hasPreviousRoot = true;
  req.previousRoot = rootPlacement(d.model, q).translation() - Vec3(0.15, 0, 0);
  ContactResult r;
  gen.generate(req, r);
  ASSERT_EQ(r.status, ContactStatus::Success) << toString(r.status);
  EXPECT_GT(r.candidates, 0);
  EXPECT_GE(r.tried, 1);
  expectOnScene(d, scene, r, rleg);
  const std::string touched = scene.obstacle(static_cast<std::size_t>(r.contact.obstacle)).name();
  EXPECT_TRUE(touched == "step1" || touched == "step2" || touched == "floor") << touched;
  EXPECT_GE(r.robustness, 0.0);
  EXPECT_EQ(r.rejected.total(), r.tried - 1);
  EXPECT_EQ(gen.counts().success, 1);
  // Only the limb's joints moved.
  for (int i = 0; i < d.model.nq(); ++i) {
    const auto& qi = d.limbs[static_cast<std::size_t>(rleg)].qIndices;
    if (std::find(qi.begin(), qi.end(), i) == qi.end()) {
      EXPECT_EQ(r.configuration[i], q[i]) << d.model.qName(i);
    }
  }
}

TEST(ContactGenerator, HyqFootOnRubble) {
  const RobotDescription& d = test::hyq();
  int successes = 0;
  for (std::uint64_t seed = 1; seed <= 6; ++seed) {
    const Scene scene = test::rubbleScene(seed);
    ContactGenerator gen(d, scene, test::databases(d));
    const VecX q = test::hyqStanding();
    std::vector<LimbContact> stance;
    for (const char* l : {"rf", "lh", "rh"}) stance.push_back(test::contactAt(d, d.limbIndex(l), q));
    ContactRequest req = test::placeLimb(q, d.limbIndex("lf"), stance);
    ContactResult r;
    gen.generate(req, r);
    if (r.status == ContactStatus::Success) {
      ++successes;
      expectOnScene(d, scene, r, req.limb);
    }
    EXPECT_EQ(gen.counts().total(), 1);
  }
  EXPECT_GE(successes, 5);
}

TEST(ContactGenerator, FailureReasons) {
  const RobotDescription& d = test::hrp2();
  const Scene scene = test::stairsScene();
  const VecX q0 = test::hrp2OnStep();
  const int rleg = d.limbIndex("rleg"), lleg = d.limbIndex("lleg");
  const std::vector<LimbContact> stance{test::contactAt(d, lleg, q0)};
  ContactRequest req;
  req.limb = rleg;
  req.contacts = &stance;
  ContactResult r;
  {
    // Root 3 m above the stairs: nothing within reach.
    ContactGenerator gen(d, scene, test::databases(d));
    VecX q = q0;
    q[2] += 3.0;
    req.configuration = &q;
    gen.generate(req, r);
    EXPECT_EQ(r.status, ContactStatus::NoCandidates);
    EXPECT_EQ(r.candidates, 0);
    EXPECT_EQ(gen.counts().noCandidates, 1);
  }
  {
    // An unreachable robustness threshold: every projected candidate fails on equilibrium.
    ContactGeneratorParameters p;
    p.robustnessThreshold = 1e6;
    p.maxCandidates = 100000;
    ContactGenerator gen(d, scene, test::databases(d), p);
    req.configuration = &q0;
    gen.generate(req, r);
    EXPECT_EQ(r.status, ContactStatus::Equilibrium);
    EXPECT_GT(r.rejected.equilibrium, 0);
    EXPECT_EQ(r.rejected.total(), r.tried);
    EXPECT_EQ(r.tried, r.candidates);
    EXPECT_EQ(gen.counts().equilibrium, 1);
  }
  {
    // No other contact: a single foot cannot hold the robot, whatever the candidate.
    ContactGeneratorParameters p;
    p.maxCandidates = 10;
    ContactGenerator gen(d, scene, test::databases(d), p);
    ContactRequest alone = req;
    alone.contacts = nullptr;
    alone.configuration = &q0;
    gen.generate(alone, r);
    EXPECT_NE(r.status, ContactStatus::Success);
    EXPECT_NE(r.status, ContactStatus::NoCandidates);
  }
  {
    ContactGenerator gen(d, scene, test::databases(d));
    VecX bad(3);
    req.configuration = &bad;
    try {
      gen.generate(req, r);
      FAIL();
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()),
                "configuration: expected a configuration of size " + std::to_string(d.model.nq()));
    }
  }
}

TEST(ContactGenerator, UnknownHeuristicNamesTheLimbField) {
  RobotDescription d = loadRobotDescription(test::hrp2().file);
  d.limbs[1].heuristic = "magic";
  const Scene scene = test::stairsScene();
  std::vector<const LimbSampleDatabase*> none(d.limbs.size(), nullptr);
  try {
    ContactGenerator gen(d, scene, none);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "limbs[1].heuristic");
    EXPECT_NE(std::string(e.what()).find("unknown heuristic 'magic'"), std::string::npos);
  }
}

TEST(ContactGenerator, CollisionWithTheSceneIsRejected) {
  // A wall right in front of the right leg's candidates on the step: feet touching the wall
  // region are rejected on collision, the others may pass.
  const RobotDescription& d = test::hrp2();
  Scene scene = test::stairsScene();
  scene.add(Obstacle::box("wall", Vec3(0.02, 0.4, 0.6), makeIso(Vec3(1.16, -0.1, 0.45))));
  const VecX q = test::hrp2OnStep();
  const std::vector<LimbContact> stance{test::contactAt(d, d.limbIndex("lleg"), q)};
  ContactGeneratorParameters p;
  p.maxCandidates = 100000;
  ContactGenerator gen(d, scene, test::databases(d), p);
  ContactRequest req = test::placeLimb(q, d.limbIndex("rleg"), stance);
  ContactResult r;
  gen.generate(req, r);
  EXPECT_GT(r.rejected.collision, 0);
  if (r.status == ContactStatus::Success) expectOnScene(d, scene, r, req.limb);
}

TEST_F(RightFootOnAStair, MaintainContactKeepsThePlacement) {
  ContactResult r;
  gen.generate(req, r);
  ASSERT_EQ(r.status, ContactStatus::Success);
  const LimbContact kept = r.contact;
  // Move the root 3 cm forward and 2 cm down, keep both feet.
  VecX q2 = r.configuration;
  q2[0] += 0.03;
  q2[2] -= 0.02;
  MaintainRequest m;
  m.configuration = &q2;
  m.contact = &kept;
  m.contacts = &stance;
  ContactResult r2;
  gen.maintain(m, r2);
  ASSERT_EQ(r2.status, ContactStatus::Success) << toString(r2.status);
  RobotData data(d.model);
  forwardKinematics(d.model, data, r2.configuration);
  LimbChain chain(d.model, d.limbs[static_cast<std::size_t>(rleg)]);
  const Iso3 X_WC =
      data.X_WF[static_cast<std::size_t>(d.limbs[static_cast<std::size_t>(rleg)].effectorFrame)] * chain.X_EC();
  EXPECT_LE((X_WC.translation() - kept.position()).norm(), 1e-4);
  EXPECT_LE(Eigen::AngleAxisd(X_WC.linear() * kept.X_WC.linear().transpose()).angle(), 1e-3);
  EXPECT_EQ(r2.configuration[0], q2[0]);

  // Too far: the leg cannot keep the contact.
  VecX q3 = r.configuration;
  q3[0] += 1.0;
  m.configuration = &q3;
  gen.maintain(m, r2);
  EXPECT_EQ(r2.status, ContactStatus::Kinematic);
  EXPECT_EQ(gen.counts().kinematic, 1);
  EXPECT_EQ(gen.counts().success, 2);
}

namespace {
// Manipulability, declared as depending on the context: forces the eager path (every candidate
// evaluated exactly, then ranked).
class EagerManipulability : public Heuristic {
 public:
  const char* name() const override { return "eager_manipulability"; }
  double score(const LimbSampleDatabase& db, int sample, const HeuristicContext&) const override {
    return db.manipulability(sample);
  }
};
}  // namespace

TEST(ContactGenerator, LazyRankingEqualsEagerRanking) {
  const RobotDescription& d = test::hrp2();
  const Scene scene = test::stairsScene();
  const VecX q = test::hrp2OnStep();
  const std::vector<LimbContact> stance{test::contactAt(d, d.limbIndex("lleg"), q)};
  for (double threshold : {0.0, 1e6}) {
    ContactGeneratorParameters p;
    p.robustnessThreshold = threshold;
    p.maxCandidates = 60;
    ContactGenerator lazy(d, scene, test::databases(d), p);
    ContactGenerator eager(d, scene, test::databases(d), p);
    eager.setHeuristic(d.limbIndex("rleg"), std::make_unique<EagerManipulability>());
    ContactRequest req = test::placeLimb(q, d.limbIndex("rleg"), stance);
    ContactResult a, b;
    lazy.generate(req, a);
    eager.generate(req, b);
    EXPECT_EQ(a.status, b.status);
    EXPECT_EQ(a.sample, b.sample);
    EXPECT_EQ(a.tried, b.tried);
    EXPECT_EQ(a.rejected.kinematic, b.rejected.kinematic);
    EXPECT_EQ(a.rejected.unsupported, b.rejected.unsupported);
    EXPECT_EQ(a.rejected.collision, b.rejected.collision);
    EXPECT_EQ(a.rejected.equilibrium, b.rejected.equilibrium);
    if (a.status == ContactStatus::Success) {
      EXPECT_EQ(a.configuration, b.configuration);
    }
    EXPECT_LE(a.candidates, b.candidates);
  }
}
