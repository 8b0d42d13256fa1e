// Heap allocations of the IK hot path, counted through the global operator new of this test
// binary (it only counts; behaviour is unchanged for the other tests).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "acyclic/contact/candidate_retrieval.hpp"
#include "acyclic/contact/limb_kinematics.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "contact/contact_test_utils.hpp"

#include "support/counting_new.hpp"

using namespace acyclic;

TEST(ContactAllocations, IkSolveAllocatesNothing) {
  const RobotDescription& d = test::hrp2();
  LimbChain chain(d.model, d.limb("rleg"));
  test::placeBase(chain, d, d.defaultConfiguration());
  LimbVector q0, q;
  chain.get(d.defaultConfiguration(), q0);
  chain.update(q0);
  IkTarget target;
  target.kind = IkTarget::Kind::Pose;
  target.position = chain.X_WC().translation() + Vec3(0.05, 0.02, 0.03);
  target.rotation = chain.X_WC().linear();
  IkParameters p;
  IkResult r;
  const long long before = acyclic::test::heapAllocations();
  int converged = 0;
  for (int k = 0; k < 50; ++k) {
    q = q0;
    converged += solveIk(chain, target, p, q, r) ? 1 : 0;
    target.kind = IkTarget::Kind::Position;
    converged += solveIk(chain, target, p, q, r) ? 1 : 0;
    target.kind = IkTarget::Kind::Pose;
  }
  EXPECT_EQ(acyclic::test::heapAllocations() - before, 0);
  EXPECT_EQ(converged, 100);
}

TEST(ContactAllocations, RetrievalAllocatesNothingOnceWarm) {
  const RobotDescription& d = test::hrp2();
  const LimbSampleDatabase& db = test::database(d, "rleg");
  const Scene scene = test::stairsScene();
  LimbChain chain(d.model, d.limb("rleg"));
  RobotData data(d.model);
  const VecX q = test::hrp2OnStep();
  forwardKinematics(d.model, data, q);
  chain.setBase(data.X_WJ[static_cast<std::size_t>(chain.parentJoint())]);
  CandidateRequest req;
  CandidateResult r;
  CandidateQueryData qd;
  findCandidates(db, scene, chain.X_WL(), req, r, qd);  // warm the buffers
  const std::size_t n = r.candidates.size();
  const long long before = acyclic::test::heapAllocations();
  for (int k = 0; k < 20; ++k) findCandidates(db, scene, chain.X_WL(), req, r, qd);
  EXPECT_EQ(acyclic::test::heapAllocations() - before, 0);
  EXPECT_EQ(r.candidates.size(), n);
  EXPECT_GT(n, 0u);
}
