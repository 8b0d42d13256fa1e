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
  test::placeBase(chain, d, q);
  return chain.X_WL();
}

// The two triangles of each cell of an (n + 1) x (n + 1) vertex grid (row-major vertices),
// counter-clockwise from above: normals up.
void addGridTriangles(TriangleMesh& terrain, int n) {
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int a = i * (n + 1) + j, b = a + (n + 1);
      terrain.triangles.emplace_back(a, b, b + 1);
      terrain.triangles.emplace_back(a, b + 1, a + 1);
    }
}

// The limb root of robot d's limb with the robot's root at a random placement: x, y in
// [-spread, spread], at its standing height plus [0, 0.1] m, a random yaw.
Iso3 randomLimbRoot(const RobotDescription& d, const std::string& limb, Rng& poses, double spread) {
  VecX q = d.defaultConfiguration();
  const double h = &d == &test::hyq() ? 0.55 : 0.65;
  setRootPlacement(
      d.model, q,
      makeIso(Vec3(poses.uniform(-spread, spread), poses.uniform(-spread, spread), h + poses.uniform(0, 0.1)),
              Quat(Eigen::AngleAxisd(poses.uniform(-3, 3), Vec3::UnitZ()))));
  return limbRoot(d, limb, q);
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

// The brute force under the request's triangle filters (normal cone, facing the limb root): the
// same scan over a scene made of the usable triangles only, mapped back to the original indices.
std::vector<Candidate> bruteForceFiltered(const LimbSampleDatabase& db, const Scene& scene, const Iso3& X_WL,
                                          const CandidateRequest& creq) {
  Scene usable;
  std::vector<std::pair<int, std::vector<int>>> source;  // per usable obstacle: original index, triangles
  for (std::size_t o = 0; o < scene.size(); ++o) {
    const Obstacle& ob = scene.obstacle(o);
    if (!ob.contact()) continue;
    TriangleMesh mesh;
    std::vector<int> kept;
    const TriangleMesh& world = ob.worldMesh();
    for (std::size_t t = 0; t < world.triangles.size(); ++t) {
      const Vec3& n = ob.worldNormals()[t];
      const Vec3& a = world.vertices[static_cast<std::size_t>(world.triangles[t][0])];
      if (n.dot(creq.surface.up.normalized()) < std::cos(creq.surface.maxAngle) - 1e-12) continue;
      if (creq.facingLimbRoot && !(n.dot(X_WL.translation() - a) > 0)) continue;
      const int base = static_cast<int>(mesh.vertices.size());
      for (int i = 0; i < 3; ++i)
        mesh.vertices.push_back(world.vertices[static_cast<std::size_t>(world.triangles[t][i])]);
      mesh.triangles.emplace_back(base, base + 1, base + 2);
      kept.push_back(static_cast<int>(t));
    }
    if (kept.empty()) continue;
    usable.add(Obstacle(ob.name(), std::move(mesh)));
    source.emplace_back(static_cast<int>(o), std::move(kept));
  }
  if (usable.empty()) return {};
  std::vector<Candidate> out = bruteForce(db, usable, X_WL, creq.epsilon);
  for (Candidate& c : out) {
    const auto& [o, kept] = source[static_cast<std::size_t>(c.obstacle)];
    c.triangle = kept[static_cast<std::size_t>(c.triangle)];
    c.obstacle = o;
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
    if (a[k].triangle == b[k].triangle && a[k].obstacle == b[k].obstacle) {
      EXPECT_LT((a[k].normal - b[k].normal).norm(), 1e-12);
    }
  }
}

// Every sample of every block evaluated lazily (as the contact generator does), in sample order.
std::vector<Candidate> lazyCandidates(const LimbSampleDatabase& db, const Scene& scene, const Iso3& X_WL,
                                      const CandidateRequest& req) {
  CandidateResult r;
  CandidateQueryData d;
  collectCandidateBlocks(db, scene, X_WL, req, r, d);
  std::vector<Candidate> out;
  for (std::size_t b = 0; b < d.blocks.size(); ++b)
    for (int i = d.blocks[b].first; i < d.blocks[b].last; ++i) {
      Candidate c;
      if (evaluateCandidate(db, scene, X_WL, req.epsilon, d, static_cast<int>(b), i, c)) out.push_back(c);
    }
  return out;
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
  for (const Candidate& c : resolveCandidates(db, X_WL, r, data)) {
    EXPECT_LE(c.distance, req.epsilon);
    EXPECT_NEAR(c.point.z(), 0.0, 1e-9);
    EXPECT_LT((c.normal - Vec3::UnitZ()).norm(), 1e-12);
    EXPECT_NEAR((X_WL * db.position(c.sample) - c.point).norm(), c.distance, 1e-9);
  }
  expectSameSets(resolveCandidates(db, X_WL, r, data), bruteForceFiltered(db, near, X_WL, req));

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
      expectSameSets(resolveCandidates(db, X_WL, r, data), bruteForceFiltered(db, scene, X_WL, req));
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
      // Every other query with the feet's 45 deg cone, every third without the facing rule.
      req.surface.maxAngle = k % 2 ? 0.785398 : M_PI;
      req.facingLimbRoot = k % 3 != 0;
      findCandidates(db, scene, X_WL, req, r, data);
      expectSameSets(resolveCandidates(db, X_WL, r, data), bruteForceFiltered(db, scene, X_WL, req));
      nonEmpty += r.candidates.empty() ? 0 : 1;
    }
  }
  EXPECT_GE(nonEmpty, 12);
}

// The triangle filters: no candidate on a face seen from behind (the floor's underside) or
// outside the normal cone; without the filters, such candidates exist for the same query.
TEST(CandidateRetrieval, SkipsTrianglesFacingAwayOrOutsideTheNormalCone) {
  const RobotDescription& d = test::hyq();
  Scene scene;
  scene.add(Obstacle::box("floor", Vec3(3, 3, 0.1), makeIso(Vec3(0, 0, -0.05), Quat::Identity())));
  scene.add(Obstacle::box("block", Vec3(0.39, 0.39, 0.15), makeIso(Vec3(0.45, 0.25, 0.075), Quat::Identity())));
  const LimbSampleDatabase& db = test::database(d, "lf");
  VecX q = d.defaultConfiguration();
  const Iso3 X_WL = limbRoot(d, "lf", q);
  CandidateResult r;
  CandidateQueryData data;
  CandidateRequest req;
  req.epsilon = 0.03;
  req.facingLimbRoot = false;
  findCandidates(db, scene, X_WL, req, r, data);
  int underside = 0, sides = 0;
  for (const Candidate& c : resolveCandidates(db, X_WL, r, data)) {
    underside += c.normal.z() < -0.99;
    sides += std::abs(c.normal.z()) < 0.01;
  }
  EXPECT_GT(underside, 0);  // the leg reaches below the 10 cm floor slab
  EXPECT_GT(sides, 0);      // and the block's side faces
  req.facingLimbRoot = true;
  findCandidates(db, scene, X_WL, req, r, data);
  ASSERT_FALSE(r.candidates.empty());
  for (const Candidate& c : resolveCandidates(db, X_WL, r, data))
    EXPECT_GT(c.normal.dot(X_WL.translation() - c.point), 0);
  req.surface.maxAngle = 0.785398;
  findCandidates(db, scene, X_WL, req, r, data);
  ASSERT_FALSE(r.candidates.empty());
  for (const Candidate& c : resolveCandidates(db, X_WL, r, data)) EXPECT_GE(c.normal.z(), std::cos(0.785398) - 1e-12);
}

// The float block filter only chooses between exact computations: on a fine random terrain
// (2.5 cm triangles, thousands of shared edges and near ties between neighbours) and a
// cylinder's narrow facets, the result still equals the brute-force scan, for every block size.
TEST(CandidateRetrieval, OctreeQueryEqualsBruteForceOnAFineTerrain) {
  TriangleMesh terrain;
  const int n = 48;
  const double step = 0.025;
  Rng rng(31);
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j)
      terrain.vertices.emplace_back(-0.6 + step * i, -0.6 + step * j, rng.uniform(-0.02, 0.02));
  addGridTriangles(terrain, n);
  Scene scene;
  scene.add(Obstacle("terrain", terrain));
  scene.add(Obstacle::cylinder("post", 0.05, 0.4, makeIso(Vec3(0.25, -0.1, 0.2), Quat::Identity())));
  CandidateResult r;
  CandidateQueryData data;
  CandidateRequest req;
  int nonEmpty = 0;
  Rng poses(5);
  for (const auto& [d, limb] : {std::pair{&test::hyq(), "lf"}, std::pair{&test::hrp2(), "rleg"}}) {
    const LimbSampleDatabase& db = test::database(*d, limb);
    for (int k = 0; k < 6; ++k) {
      const Iso3 X_WL = randomLimbRoot(*d, limb, poses, 0.3);
      req.epsilon = k % 2 ? 0.03 : 0.01;
      req.blockLevels = 1 + k % 3;
      findCandidates(db, scene, X_WL, req, r, data);
      expectSameSets(resolveCandidates(db, X_WL, r, data), bruteForceFiltered(db, scene, X_WL, req));
      nonEmpty += r.candidates.size() > 50 ? 1 : 0;
    }
  }
  EXPECT_GE(nonEmpty, 8);
}

// A terrain of more than 4096 triangles enters the query as its BVH's root node, refined during
// the octree descent near the samples, and the exact test descends the nodes left in a block
// (docs/contact-generation.md): the result still equals the brute-force scan, with the terrain
// posed (rotated, shifted) in the world, and the lazy evaluation equals the full one.
TEST(CandidateRetrieval, OctreeQueryEqualsBruteForceOnALargeTerrain) {
  TriangleMesh terrain;
  const int n = 120;  // 12 m x 12 m, 10 cm cells: 28 800 triangles
  const double step = 0.1;
  Rng rng(47);
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) terrain.vertices.emplace_back(-6 + step * i, -6 + step * j, rng.uniform(-0.03, 0.03));
  addGridTriangles(terrain, n);
  Scene scene;
  scene.add(Obstacle("terrain", terrain,
                     makeIso(Vec3(0.1, -0.2, 0.01), Quat(Eigen::AngleAxisd(0.4, Vec3::UnitZ())) *
                                                        Quat(Eigen::AngleAxisd(0.03, Vec3::UnitX())))));
  CandidateResult r;
  CandidateQueryData data;
  CandidateRequest req;
  int nonEmpty = 0;
  Rng poses(8);
  for (const auto& [d, limb] : {std::pair{&test::hyq(), "lf"}, std::pair{&test::hrp2(), "rleg"}}) {
    const LimbSampleDatabase& db = test::database(*d, limb);
    for (int k = 0; k < 6; ++k) {
      const Iso3 X_WL = randomLimbRoot(*d, limb, poses, 3);
      req.epsilon = k % 2 ? 0.03 : 0.01;
      findCandidates(db, scene, X_WL, req, r, data);
      // The terrain entered as its BVH's nodes, refined near the samples: far fewer triangles
      // were prepared than the mesh has.
      EXPECT_GT(data.nodeElements, 0);
      EXPECT_LT(r.trianglesConsidered, static_cast<int>(scene.triangleCount() / 16));
      const std::vector<Candidate> all = resolveCandidates(db, X_WL, r, data);
      expectSameSets(all, bruteForceFiltered(db, scene, X_WL, req));
      // The lazy phases (blocks, then the exact test per sample, as the contact generator uses
      // them) give the same candidates, to the bit.
      const std::vector<Candidate> lazy = lazyCandidates(db, scene, X_WL, req);
      ASSERT_EQ(lazy.size(), all.size());
      for (std::size_t c = 0; c < all.size(); ++c) {
        EXPECT_EQ(lazy[c].sample, all[c].sample);
        EXPECT_EQ(lazy[c].triangle, all[c].triangle);
        EXPECT_EQ(lazy[c].point, all[c].point);
        EXPECT_EQ(lazy[c].distance, all[c].distance);
      }
      nonEmpty += r.candidates.size() > 50 ? 1 : 0;
    }
  }
  EXPECT_GE(nonEmpty, 6);  // 7 with these seeds
}

namespace {

// The node-element query and the triangle-by-triangle one (nodeTriangles above the mesh size)
// agree to the bit, nearest triangle included (ties at shared vertices go to the lowest index).
void expectPathsAgree(const LimbSampleDatabase& db, const Scene& scene, const Scene& compact, const Iso3& X_WL,
                      CandidateRequest req, int& nonEmpty) {
  req.nodeTriangles = 64;
  const std::vector<Candidate> nodes = lazyCandidates(db, scene, X_WL, req);
  const std::vector<Candidate> compactNodes = lazyCandidates(db, compact, X_WL, req);
  CandidateResult r;
  CandidateQueryData d;
  findCandidates(db, scene, X_WL, req, r, d);
  const std::vector<Candidate> nodesFull = resolveCandidates(db, X_WL, r, d);
  findCandidates(db, compact, X_WL, req, r, d);
  const std::vector<Candidate> compactFull = resolveCandidates(db, X_WL, r, d);
  req.nodeTriangles = std::size_t(1) << 40;
  const std::vector<Candidate> tris = lazyCandidates(db, scene, X_WL, req);
  findCandidates(db, scene, X_WL, req, r, d);
  const std::vector<Candidate> trisFull = resolveCandidates(db, X_WL, r, d);
  ASSERT_EQ(nodes.size(), tris.size());
  ASSERT_EQ(nodesFull.size(), tris.size());
  ASSERT_EQ(trisFull.size(), tris.size());
  ASSERT_EQ(compactNodes.size(), tris.size());
  ASSERT_EQ(compactFull.size(), tris.size());
  for (std::size_t k = 0; k < tris.size(); ++k)
    for (const std::vector<Candidate>* v : {&nodes, &nodesFull, &trisFull, &compactNodes, &compactFull}) {
      const Candidate& a = (*v)[k];
      const Candidate& b = tris[k];
      EXPECT_EQ(a.sample, b.sample);
      EXPECT_EQ(a.obstacle, b.obstacle);
      EXPECT_EQ(a.triangle, b.triangle) << "sample " << b.sample;
      EXPECT_EQ(a.point, b.point);
      EXPECT_EQ(a.distance, b.distance);
      EXPECT_EQ(a.normal, b.normal);
    }
  nonEmpty += tris.size() > 20 ? 1 : 0;
}

}  // namespace

// A pyramid field: every sample nearest to a peak or a valley is at the same distance from all
// the triangles sharing that vertex, an exact tie. The same candidates, to the bit, from the
// obstacle's triangles, from FCL's BVH nodes and from the compact hierarchy's nodes.
TEST(CandidateRetrieval, NodeElementsAndTrianglesGiveTheSameCandidatesToTheBit) {
  TriangleMesh terrain;
  const int n = 40;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) terrain.vertices.emplace_back(-1 + 0.05 * i, -1 + 0.05 * j, 0.04 * ((i + j) % 2));
  addGridTriangles(terrain, n);
  const Iso3 X_WO = makeIso(Vec3(0.02, -0.01, 0), Quat(Eigen::AngleAxisd(0.3, Vec3::UnitZ())));
  Scene scene, compact;  // FCL's hierarchy, and the compact one of large meshes
  scene.add(Obstacle("pyramids", terrain, X_WO, ObstacleKind::Mesh, BvhLayout::Fcl));
  compact.add(Obstacle("pyramids", terrain, X_WO, ObstacleKind::Mesh, BvhLayout::Compact));
  Rng poses(12);
  int nonEmpty = 0;
  for (const auto& [d, limb] : {std::pair{&test::hyq(), "lf"}, std::pair{&test::hrp2(), "rleg"}}) {
    const LimbSampleDatabase& db = test::database(*d, limb);
    for (int k = 0; k < 6; ++k) {
      const Iso3 X_WL = randomLimbRoot(*d, limb, poses, 0.4);
      CandidateRequest req;
      req.epsilon = k % 2 ? 0.03 : 0.01;
      req.surface.maxAngle = k % 3 ? M_PI : 0.8;
      expectPathsAgree(db, scene, compact, X_WL, req, nonEmpty);
    }
  }
  EXPECT_GE(nonEmpty, 6);
}
