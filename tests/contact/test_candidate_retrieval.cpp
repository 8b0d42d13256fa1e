// Candidate retrieval: samples near a reachable plane, none when out of reach, and the octree
// query equal to a brute-force scan of every sample.
#include <gtest/gtest.h>

#include "acyclic/contact/candidate_retrieval.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "contact/contact_test_utils.hpp"

using namespace acyclic;

namespace {

Iso3 limbRoot(const RobotDescription& d, const std::string& limb, const VecX& q) {
  LimbChain chain(d.model, d.limb(limb));
  RobotData data(d.model);
  forwardKinematics(d.model, data, q);
  chain.setBase(data.X_WJ[static_cast<std::size_t>(chain.parentJoint())]);
  return chain.X_WL();
}

// Every sample, exact nearest point of the scene's usable surfaces (scene module).
std::vector<Candidate> bruteForce(const LimbSampleDatabase& db, const Scene& scene, const Iso3& X_WL, double eps) {
  std::vector<Candidate> out;
  NearestPointRequest req;
  req.filter.contactOnly = true;
  req.maxDistance = eps;
  NearestPointResult r;
  SceneQueryData data;
  for (int i = 0; i < db.size(); ++i) {
    if (!nearestSurfacePoint(scene, X_WL * db.position(i), req, r, data)) continue;
    Candidate c;
    c.sample = i;
    c.distance = r.distance;
    c.point = r.point;
    c.normal = r.normal;
    c.obstacle = r.obstacle;
    c.triangle = r.triangle;
    out.push_back(c);
  }
  return out;
}

void expectSameSets(const std::vector<Candidate>& a, const std::vector<Candidate>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].sample, b[k].sample);
    EXPECT_NEAR(a[k].distance, b[k].distance, 1e-9);
    EXPECT_LT((a[k].point - b[k].point).norm(), 1e-9);
    // On a shared edge both triangles are nearest; the normals then differ, the point does not.
    if (a[k].triangle == b[k].triangle && a[k].obstacle == b[k].obstacle)
      EXPECT_LT((a[k].normal - b[k].normal).norm(), 1e-12);
  }
}

}  // namespace

TEST(CandidateRetrieval, FindsSamplesNearAReachablePlaneAndNoneOutOfReach) {
  const RobotDescription& d = test::hrp2();
  const LimbSampleDatabase& db = test::database(d, "rleg");
  const VecX q = d.defaultConfiguration();  // half-sitting: soles at z = 0
  const Iso3 X_WL = limbRoot(d, "rleg", q);
  CandidateRequest req;
  req.epsilon = 0.03;
  CandidateResult r;
  CandidateQueryData data;

  Scene near;
  near.add(Obstacle::box("ground", Vec3(4, 4, 0.1), makeIso(Vec3(0, 0, -0.05))));
  findCandidates(db, near, X_WL, req, r, data);
  EXPECT_GT(r.candidates.size(), 20u);
  EXPECT_LT(r.samplesTested, db.size() / 4);  // only the samples of voxels near the plane
  for (const Candidate& c : r.candidates) {
    EXPECT_LE(c.distance, req.epsilon);
    EXPECT_NEAR(c.point.z(), 0.0, 1e-9);
    EXPECT_LT((c.normal - Vec3::UnitZ()).norm(), 1e-12);
    EXPECT_NEAR((X_WL * db.position(c.sample) - c.point).norm(), c.distance, 1e-9);
  }
  expectSameSets(r.candidates, bruteForce(db, near, X_WL, req.epsilon));

  Scene far;
  far.add(Obstacle::box("ground", Vec3(4, 4, 0.1), makeIso(Vec3(0, 0, -1.55))));  // 1.5 m below the soles
  findCandidates(db, far, X_WL, req, r, data);
  EXPECT_TRUE(r.candidates.empty());
  EXPECT_EQ(r.samplesTested, 0);

  // Non-contact obstacles are ignored.
  Scene hidden2;
  Obstacle o = Obstacle::box("ground", Vec3(4, 4, 0.1), makeIso(Vec3(0, 0, -0.05)));
  o.setContact(false);
  hidden2.add(std::move(o));
  findCandidates(db, hidden2, X_WL, req, r, data);
  EXPECT_TRUE(r.candidates.empty());
}

TEST(CandidateRetrieval, OctreeQueryEqualsBruteForceOnStairs) {
  const RobotDescription& d = test::hrp2();
  const Scene scene = test::stairsScene();
  Rng rng(17);
  CandidateResult r;
  CandidateQueryData data;
  CandidateRequest req;
  int nonEmpty = 0;
  for (const char* limb : {"rleg", "rarm"}) {
    const LimbSampleDatabase& db = test::database(d, limb);
    for (int k = 0; k < 12; ++k) {
      VecX q = d.defaultConfiguration();
      const Quat yaw(Eigen::AngleAxisd(rng.uniform(-0.5, 0.5), Vec3::UnitZ()));
      const Quat tilt(Eigen::AngleAxisd(rng.uniform(-0.2, 0.2), Vec3(1, 1, 0).normalized()));
      setRootPlacement(d.model, q,
                       makeIso(Vec3(rng.uniform(0.6, 1.5), rng.uniform(-0.5, 0.1), rng.uniform(0.6, 1.0)), yaw * tilt));
      const Iso3 X_WL = limbRoot(d, limb, q);
      req.epsilon = k % 2 ? 0.05 : 0.02;
      req.blockLevels = k % 4;  // the block size changes the work, never the result
      findCandidates(db, scene, X_WL, req, r, data);
      expectSameSets(r.candidates, bruteForce(db, scene, X_WL, req.epsilon));
      nonEmpty += r.candidates.empty() ? 0 : 1;
    }
  }
  EXPECT_GE(nonEmpty, 12);
}

TEST(CandidateRetrieval, OctreeQueryEqualsBruteForceOnRubble) {
  const RobotDescription& d = test::hyq();
  const Scene scene = test::rubbleScene(4);
  Rng rng(23);
  CandidateResult r;
  CandidateQueryData data;
  CandidateRequest req;
  req.epsilon = 0.04;
  int nonEmpty = 0;
  for (const char* limb : {"lf", "rh"}) {
    const LimbSampleDatabase& db = test::database(d, limb);
    for (int k = 0; k < 12; ++k) {
      VecX q = d.defaultConfiguration();
      setRootPlacement(d.model, q,
                       makeIso(Vec3(rng.uniform(-0.6, 0.6), rng.uniform(-0.6, 0.6), rng.uniform(0.5, 0.7)),
                               Quat(Eigen::AngleAxisd(rng.uniform(-3, 3), Vec3::UnitZ()))));
      const Iso3 X_WL = limbRoot(d, limb, q);
      findCandidates(db, scene, X_WL, req, r, data);
      expectSameSets(r.candidates, bruteForce(db, scene, X_WL, req.epsilon));
      nonEmpty += r.candidates.empty() ? 0 : 1;
    }
  }
  EXPECT_GE(nonEmpty, 12);
}
