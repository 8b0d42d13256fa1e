// The contact sequence planner (Algorithms 1-3) on straight key root configurations, without a
// guide: invariants of every state and transition, the FIFO queues, determinism.
#include <gtest/gtest.h>

#include <set>

#include "acyclic/contact/contact_sequence_planner.hpp"
#include "contact/contact_test_utils.hpp"

using namespace acyclic;

namespace {

std::vector<RootConfiguration> straightKeys(const RootConfiguration& a, const Vec3& delta, int n) {
  std::vector<RootConfiguration> keys;
  for (int i = 0; i <= n; ++i) {
    RootConfiguration r = a;
    r.position += delta * (static_cast<double>(i) / n);
    keys.push_back(r);
  }
  return keys;
}

struct HyqFlat {
  Scene scene;
  std::vector<const LimbSampleDatabase*> dbs;
  RootConfiguration start;
  HyqFlat() {
    scene.add(Obstacle::box("floor", Vec3(6, 4, 0.1), makeIso(Vec3(0, 0, -0.05))));
    for (const Limb& l : test::hyq().limbs) dbs.push_back(&test::database(test::hyq(), l.name, 3000));
    start = RootConfiguration(Vec3(0, 0, 0.59257), Quat::Identity());
  }
};

// Contacts broken / made between two states, as verifyPlan counts them.
std::pair<std::set<int>, std::set<int>> changes(const State& a, const State& b) {
  std::set<int> broke, made;
  for (const LimbContact& c : a.contacts) {
    const LimbContact* d = b.contact(c.limb);
    const bool moved = d && (d->position() - c.position()).norm() > 1e-6;
    if (!d || moved) broke.insert(c.limb);
    if (moved) made.insert(c.limb);
  }
  for (const LimbContact& c : b.contacts)
    if (!a.contact(c.limb)) made.insert(c.limb);
  return {broke, made};
}

}  // namespace

TEST(ContactState, QueuesAreFifo) {
  State s;
  s.freeLimbs = {0, 1, 2};
  LimbContact c;
  c.limb = 1;
  s.makeContact(c);
  c.limb = 0;
  s.makeContact(c);
  EXPECT_EQ(s.freeLimbs, std::deque<int>({2}));
  EXPECT_EQ(s.contactLimbs, std::deque<int>({1, 0}));  // oldest contact first
  ASSERT_EQ(s.contacts.size(), 2u);
  EXPECT_EQ(s.contacts[0].limb, 0);  // contacts sorted by limb
  s.breakContact(1);
  EXPECT_EQ(s.freeLimbs, std::deque<int>({2, 1}));  // newest free last
  EXPECT_EQ(s.contactLimbs, std::deque<int>({0}));
  EXPECT_FALSE(s.inContact(1));
  EXPECT_TRUE(s.inContact(0));
}

TEST(ContactState, RootRoundTrip) {
  const RobotDescription& d = test::hrp2();
  VecX q = d.defaultConfiguration();
  ExtraRootJoints extra(2);
  extra << 0.1, -0.05;
  const RootConfiguration r(Vec3(0.3, -0.2, 0.7), Quat(Eigen::AngleAxisd(0.2, Vec3::UnitZ())), extra);
  setRoot(d, r, q);
  const RootConfiguration back = rootOf(d, q);
  EXPECT_LT((back.position - r.position).norm(), 1e-12);
  EXPECT_LT(back.orientation.angularDistance(r.orientation), 1e-9);
  EXPECT_LT((back.extraJoints - r.extraJoints).norm(), 1e-12);
}

TEST(ContactSequencePlanner, InitialStateHasTheFourStanceFeet) {
  HyqFlat f;
  SequencePlannerParameters p;
  ContactSequencePlanner planner(test::hyq(), f.scene, f.dbs, p);
  State s;
  ASSERT_TRUE(planner.initialState(f.start, nullptr, s)) << planner.diagnostics().reason;
  EXPECT_EQ(s.contacts.size(), 4u);
  EXPECT_TRUE(s.freeLimbs.empty());
  EXPECT_GT(s.robustness, 0);
  for (const LimbContact& c : s.contacts) EXPECT_NEAR(c.position().z(), 0.0, 1e-3);
}

TEST(ContactSequencePlanner, InitialStateFailsInTheAir) {
  HyqFlat f;
  ContactSequencePlanner planner(test::hyq(), f.scene, f.dbs, SequencePlannerParameters{});
  State s;
  RootConfiguration high = f.start;
  high.position.z() += 1.0;  // no limb reaches the floor
  EXPECT_FALSE(planner.initialState(high, nullptr, s));
  EXPECT_NE(planner.diagnostics().reason.find("initial state: no contact"), std::string::npos)
      << planner.diagnostics().reason;
  const SequenceResult r = planner.plan({high});
  EXPECT_EQ(r.status, SequenceStatus::InvalidStart);
}

TEST(ContactSequencePlanner, HyqWalksForwardWithOneChangeAtATime) {
  HyqFlat f;
  SequencePlannerParameters p;
  ContactSequencePlanner planner(test::hyq(), f.scene, f.dbs, p);
  const auto keys = straightKeys(f.start, Vec3(0.6, 0, 0), 8);
  const SequenceResult r = planner.plan(keys);
  ASSERT_TRUE(r.success()) << r.diagnostics.reason << " at key " << r.diagnostics.keyConfiguration;
  ASSERT_GE(r.states.size(), keys.size());
  EXPECT_LT((r.states.back().root.position - keys.back().position).norm(), 1e-12);
  int contactChanges = 0;
  for (std::size_t i = 0; i < r.states.size(); ++i) {
    State s = r.states[i];
    EXPECT_TRUE(planner.validState(s)) << "state " << i << ": " << planner.diagnostics().reason;
    EXPECT_GE(s.robustness, 0);
    EXPECT_EQ(s.contacts.size() + s.freeLimbs.size(), 4u);
    if (i == 0) continue;
    const auto [broke, made] = changes(r.states[i - 1], s);
    EXPECT_LE(broke.size(), 1u) << "state " << i;
    EXPECT_LE(made.size(), 1u) << "state " << i;
    EXPECT_EQ(broke.empty() ? -1 : *broke.begin(), s.broke) << "state " << i;
    EXPECT_EQ(made.empty() ? -1 : *made.begin(), s.made) << "state " << i;
    contactChanges += static_cast<int>(broke.size() + made.size());
  }
  EXPECT_GT(contactChanges, 0);  // 0.6 m cannot be walked without stepping
  EXPECT_GT(r.diagnostics.outcomes.success, 0);
}

TEST(ContactSequencePlanner, Deterministic) {
  HyqFlat f;
  const auto keys = straightKeys(f.start, Vec3(0.4, 0, 0), 5);
  ContactSequencePlanner a(test::hyq(), f.scene, f.dbs, SequencePlannerParameters{});
  ContactSequencePlanner b(test::hyq(), f.scene, f.dbs, SequencePlannerParameters{});
  const SequenceResult ra = a.plan(keys), rb = b.plan(keys);
  ASSERT_EQ(ra.states.size(), rb.states.size());
  for (std::size_t i = 0; i < ra.states.size(); ++i) {
    EXPECT_EQ(ra.states[i].q, rb.states[i].q) << "state " << i;
    EXPECT_EQ(ra.states[i].contactLimbs, rb.states[i].contactLimbs) << "state " << i;
  }
}

TEST(ContactSequencePlanner, FailureNamesTheKeyConfiguration) {
  HyqFlat f;
  SequencePlannerParameters p;
  p.maxTries = 0;
  ContactSequencePlanner planner(test::hyq(), f.scene, f.dbs, p);
  // A 2 m jump between two key configurations: no contact can be kept or made.
  std::vector<RootConfiguration> keys = {f.start, f.start};
  keys[1].position.x() += 2.0;
  const SequenceResult r = planner.plan(keys);
  EXPECT_EQ(r.status, SequenceStatus::Failed);
  EXPECT_EQ(r.diagnostics.keyConfiguration, 1);
  EXPECT_NE(r.diagnostics.reason.find("cannot both be maintained"), std::string::npos) << r.diagnostics.reason;
  EXPECT_STREQ(toString(SequenceStatus::Failed), "failed");
}

TEST(ContactSequencePlanner, GivenStartConfigurationKeepsItsStanceAndMakesNoOtherContact) {
  HyqFlat f;
  ContactSequencePlanner planner(test::hyq(), f.scene, f.dbs, SequencePlannerParameters{});
  VecX q = test::hyq().defaultConfiguration();
  // Lift the right hind foot off the floor (more knee flexion): three stance feet remain.
  const RobotModel& m = test::hyq().model;
  q[m.joint(m.jointId("rh_kfe_joint")).idxQ] += 0.4;
  State s;
  ASSERT_TRUE(planner.initialState(f.start, &q, s)) << planner.diagnostics().reason;
  EXPECT_EQ(s.contacts.size(), 3u);
  EXPECT_EQ(s.freeLimbs, std::deque<int>({test::hyq().limbIndex("rh")}));
  EXPECT_LT((s.q - q).norm(), 1e-3);  // the stance was already on the floor: MaintainContact barely moves it
}
