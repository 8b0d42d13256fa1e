#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/convex.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "acyclic/core/error.hpp"
#include "acyclic/core/rng.hpp"
#include "acyclic/core/se3.hpp"
#include "acyclic/reachability/reachability_checker.hpp"
#include "acyclic/reachability/rom_builder.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "acyclic/scene/scene.hpp"
#include "acyclic/scene/scene_query.hpp"

using namespace acyclic;

namespace {
struct Robot {
  RobotDescription d;
  ReachabilityVolumes v;
};
const Robot& hrp2() {
  static const Robot r = [] {
    Robot x{loadRobotDescription(ACYCLIC_DATA_DIR "/robots/hrp2/hrp2.yaml"), {}};
    RomParameters p;
    p.samples = 20000;
    p.seed = 1;
    std::vector<ConvexPolytope> roms;
    for (int k = 0; k < static_cast<int>(x.d.limbs.size()); ++k) roms.push_back(buildRom(x.d, k, p).rom);
    x.v = ReachabilityVolumes(x.d, std::move(roms));
    return x;
  }();
  return r;
}

Scene flatGround() {
  Scene s;
  s.add(Obstacle::box("floor", Vec3(6, 4, 0.1), makeIso(Vec3(0, 0, -0.05))));
  return s;
}

// flatGround() and three 15 cm steps from x = 1 m.
Scene groundAndSteps() {
  Scene s = flatGround();
  for (int i = 0; i < 3; ++i) {
    const double h = 0.15 * (i + 1);
    s.add(Obstacle::box("step" + std::to_string(i), Vec3(0.3, 1.0, h), makeIso(Vec3(1.15 + 0.3 * i, 0, h / 2))));
  }
  return s;
}

RootConfiguration standing(const Robot& r, const Vec3& p, double yaw = 0) {
  RootConfiguration q(p, Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ())));
  q.extraJoints = ExtraRootJoints::Zero(r.v.extraJointCount());
  return q;
}
constexpr double kHalfSittingHeight = 0.648702;

// A checker of `r` over flatGround() and an exhaustive request (every limb tested).
struct FlatGroundCheck {
  explicit FlatGroundCheck(const Robot& r) : checker(r.v, scene) { request.exhaustive = true; }
  const Scene scene = flatGround();
  ReachabilityChecker checker;
  ReachabilityRequest request;
};

// The limbs' volumes as FCL convex objects (the reference the checker is compared with); the
// objects' placements are set by the caller.
std::vector<std::unique_ptr<fcl::CollisionObjectd>> romObjects(const ReachabilityVolumes& v) {
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> roms;
  for (const auto& l : v.limbs()) {
    auto vertices =
        std::make_shared<std::vector<fcl::Vector3d>>(l.rom.mesh.vertices.begin(), l.rom.mesh.vertices.end());
    auto faces = std::make_shared<std::vector<int>>();
    for (const auto& t : l.rom.mesh.triangles) faces->insert(faces->end(), {3, t[0], t[1], t[2]});
    roms.push_back(
        std::make_unique<fcl::CollisionObjectd>(std::make_shared<fcl::Convexd>(vertices, l.rom.faceCount(), faces)));
  }
  return roms;
}
}  // namespace

TEST(ReachabilityVolumes, LimbRootPlacementMatchesForwardKinematics) {
  const Robot& r = hrp2();
  ASSERT_EQ(r.v.extraJointCount(), 2);
  RobotData data(r.d.model);
  Rng rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    RootConfiguration q0(Vec3(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0, 1)), rng.quaternion());
    q0.extraJoints.resize(2);
    q0.extraJoints << rng.uniform(-0.5, 0.5), rng.uniform(0, 0.8);
    VecX q = r.d.defaultConfiguration();
    setRootPlacement(r.d.model, q, q0.placement());
    for (int i = 0; i < 2; ++i) q[r.d.model.joint(r.d.extraRootJoints[i]).idxQ] = q0.extraJoints[i];
    forwardKinematics(r.d.model, data, q);
    for (int k = 0; k < r.v.limbCount(); ++k) {
      const Joint& J = r.d.model.joint(r.d.limbs[static_cast<std::size_t>(k)].rootJoint);
      const Iso3 expected = data.X_WJ[static_cast<std::size_t>(J.parent)] * J.X_PJ;
      EXPECT_TRUE(r.v.limbRootPlacement(k, q0).isApprox(expected, 1e-12)) << r.v.limb(k).limb;
    }
  }
  EXPECT_EQ(r.v.trunk().boxes.size(), 5u);
  EXPECT_EQ(r.v.limbIndex("rarm"), 2);
  try {
    r.v.limbIndex("tail");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "unknown limb 'tail' (known: rleg, lleg, rarm, larm)");
  }
}

// W0 boxes on bodies below the extra root joints (HRP-2: CHEST_LINK1 and HEAD_LINK1 below
// CHEST_JOINT0/1) follow those joints: the box keeps its place on its body, as forward
// kinematics places the body; boxes on the root body (BODY, upper legs) do not move.
TEST(ReachabilityVolumes, TrunkBoxesFollowTheExtraRootJoints) {
  const Robot& r = hrp2();
  const TrunkVolume& w0 = r.v.trunk();
  ASSERT_EQ(w0.boxes.size(), 5u);
  RobotData ref(r.d.model), data(r.d.model);
  VecX q = r.d.defaultConfiguration();
  setRootPlacement(r.d.model, q, Iso3::Identity());
  forwardKinematics(r.d.model, ref, q);
  Rng rng(9);
  int moved = 0;
  for (int trial = 0; trial < 10; ++trial) {
    ExtraRootJoints e(2);
    e << rng.uniform(-0.5, 0.5), rng.uniform(0.1, 0.8);
    VecX qe = q;
    for (int i = 0; i < 2; ++i) qe[r.d.model.joint(r.d.extraRootJoints[i]).idxQ] = e[i];
    forwardKinematics(r.d.model, data, qe);
    for (std::size_t b = 0; b < w0.boxes.size(); ++b) {
      const int j = w0.boxes[b].joint;
      // The body's motion from the default posture, applied to the default box.
      const Iso3 expected =
          data.X_WJ[static_cast<std::size_t>(j)] * ref.X_WJ[static_cast<std::size_t>(j)].inverse() * w0.boxes[b].X_RB;
      EXPECT_TRUE(w0.boxInRoot(b, e).isApprox(expected, 1e-12)) << w0.boxes[b].source;
      const bool onChest = w0.boxes[b].source == "link CHEST_LINK1" || w0.boxes[b].source == "link HEAD_LINK1";
      EXPECT_EQ(!w0.chains[b].empty(), onChest) << w0.boxes[b].source;
      moved += (w0.boxInRoot(b, e).translation() - w0.boxes[b].X_RB.translation()).norm() > 0.02;
    }
  }
  EXPECT_GE(moved, 10);  // the head moves by centimetres when the chest pitches
  // At the default values every box is where the description put it.
  for (std::size_t b = 0; b < w0.boxes.size(); ++b)
    EXPECT_TRUE(w0.boxInRoot(b, ExtraRootJoints::Zero(2)).isApprox(w0.boxes[b].X_RB, 1e-12));
}

TEST(ReachabilityChecker, FloatingInTheAirIsInvalid) {
  const Robot& r = hrp2();
  FlatGroundCheck f(r);
  ReachabilityChecker& checker = f.checker;
  ReachabilityRequest& req = f.request;
  ReachabilityResult res;
  EXPECT_FALSE(checker.check(standing(r, Vec3(0, 0, 2.5)), req, res));
  EXPECT_FALSE(res.trunkCollision);
  EXPECT_EQ(res.limbsTouchingNothing().size(), 4u);
  EXPECT_EQ(res.reason(), "no limb touches a usable surface");
}

TEST(ReachabilityChecker, StandingHeightAboveFlatGroundIsValid) {
  const Robot& r = hrp2();
  FlatGroundCheck f(r);
  ReachabilityChecker& checker = f.checker;
  ReachabilityRequest& req = f.request;
  ReachabilityResult res;
  EXPECT_TRUE(checker.check(standing(r, Vec3(0.3, -0.2, kHalfSittingHeight), 0.7), req, res)) << res.reason();
  EXPECT_EQ(res.reason(), "valid");
  EXPECT_TRUE(res.limbTouches[0] && res.limbTouches[1]);  // both legs reach the floor
  EXPECT_EQ(res.limbObstacle[0], 0);
  // Both legs required, legs only on near-horizontal surfaces: still valid.
  req.requiredLimbs = {0, 1};
  req.filters = {SurfaceFilter{0.785398}, SurfaceFilter{0.785398}};
  EXPECT_TRUE(checker.check(standing(r, Vec3(0.3, -0.2, kHalfSittingHeight)), req, res)) << res.reason();
  // The trunk scaled by 1.2 passes above the floor; so low that the thighs' boxes hit it: invalid.
  EXPECT_FALSE(checker.check(standing(r, Vec3(0, 0, 0.25)), req, res));
  EXPECT_TRUE(res.trunkCollision);
  EXPECT_EQ(res.trunkObstacle, 0);
  EXPECT_EQ(res.reason(), "trunk collision");
}

TEST(ReachabilityChecker, TrunkThroughAWallIsInvalid) {
  const Robot& r = hrp2();
  Scene scene = flatGround();
  scene.add(Obstacle::box("wall", Vec3(0.1, 3, 2), makeIso(Vec3(1.0, 0, 1.0))));
  ReachabilityChecker checker(r.v, scene);
  ReachabilityRequest req;
  ReachabilityResult res;
  EXPECT_FALSE(checker.check(standing(r, Vec3(1.0, 0, kHalfSittingHeight)), req, res));
  EXPECT_TRUE(res.trunkCollision);
  EXPECT_EQ(res.trunkObstacle, 1);
  EXPECT_TRUE(checker.check(standing(r, Vec3(0.3, 0, kHalfSittingHeight)), req, res)) << res.reason();
  EXPECT_FALSE(checker.trunkFree(standing(r, Vec3(1.0, 0, kHalfSittingHeight)), 1.0));
  EXPECT_TRUE(checker.trunkFree(standing(r, Vec3(0.3, 0, kHalfSittingHeight)), 1.0));
}

TEST(ReachabilityChecker, SurfaceFiltersAndRequiredLimbs) {
  const Robot& r = hrp2();
  // Only a vertical wall next to the robot, nothing below: hands may lean on it, legs may not.
  Scene scene;
  scene.add(Obstacle::box("wall", Vec3(0.1, 3, 3), makeIso(Vec3(0.45, 0, 1.0))));
  ReachabilityChecker checker(r.v, scene);
  const RootConfiguration q = standing(r, Vec3(0, 0, 1.0));
  const SurfaceFilter legs{0.785398};
  ReachabilityRequest req;
  req.filters = {legs, legs, {}, {}};
  req.exhaustive = true;
  ReachabilityResult res;
  EXPECT_TRUE(checker.check(q, req, res)) << res.reason();
  EXPECT_FALSE(res.limbTouches[0]);
  EXPECT_FALSE(res.limbTouches[1]);
  EXPECT_TRUE(res.limbTouches[2] || res.limbTouches[3]);
  // Without the filter the legs' volumes reach the wall too.
  EXPECT_TRUE(checker.limbTouches(0, q));
  EXPECT_FALSE(checker.limbTouches(0, q, legs));
  req.requiredLimbs = {0, 1};
  EXPECT_FALSE(checker.check(q, req, res));
  EXPECT_EQ(res.requiredLimbFailed, 0);
  EXPECT_EQ(res.reason(), "required limb 0 touches no usable surface");
  // A non-contact obstacle is never a support.
  Scene posts;
  Obstacle floor = Obstacle::box("floor", Vec3(6, 4, 0.1), makeIso(Vec3(0, 0, -0.05)));
  floor.setContact(false);
  posts.add(std::move(floor));
  ReachabilityChecker c2(r.v, posts);
  EXPECT_FALSE(c2.check(standing(r, Vec3(0, 0, kHalfSittingHeight)), ReachabilityRequest{}, res));
}

TEST(ReachabilityChecker, ScaleOneAcceptsASupersetOfScaleOnePointTwo) {
  const Robot& r = hrp2();
  Scene scene = groundAndSteps();  // and a wall so that the trunk often collides
  scene.add(Obstacle::box("wall", Vec3(0.1, 3, 2), makeIso(Vec3(-0.8, 0, 1.0))));
  ReachabilityChecker checker(r.v, scene);
  Rng rng(2024);
  ReachabilityRequest s1, s12;
  s1.scale = 1.0;
  s12.scale = 1.2;
  ReachabilityResult res;
  int valid1 = 0, valid12 = 0, strict = 0;
  for (int i = 0; i < 3000; ++i) {
    RootConfiguration q = standing(r, Vec3(rng.uniform(-1, 2.5), rng.uniform(-0.8, 0.8), rng.uniform(0.2, 1.4)),
                                   rng.uniform(-3.14, 3.14));
    q.orientation = Quat(Eigen::AngleAxisd(rng.uniform(-0.3, 0.3), Vec3::UnitX())) * q.orientation;
    const bool a = checker.check(q, s12, res);
    const bool b = checker.check(q, s1, res);
    valid12 += a, valid1 += b, strict += (b && !a);
    ASSERT_TRUE(!a || b) << "valid at s = 1.2 but not at s = 1: " << q.position.transpose();
  }
  EXPECT_GT(valid12, 100);
  EXPECT_GT(strict, 0);  // s = 1 really accepts more
  EXPECT_GT(valid1, valid12);
}

TEST(ReachabilityChecker, MisuseIsAnInputError) {
  const Robot& r = hrp2();
  const Scene scene = flatGround();
  ReachabilityChecker checker(r.v, scene);
  ReachabilityResult res;
  ReachabilityRequest req;
  RootConfiguration q(Vec3(0, 0, 0.6), Quat::Identity());  // no extra joints
  try {
    checker.check(q, req, res);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "expected 2 extra root joint values, got 0");
  }
  req.scale = 0;
  try {
    checker.check(standing(r, Vec3(0, 0, 0.6)), req, res);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "scale");
  }
  req.scale = 1.2;
  req.requiredLimbs = {7};
  try {
    checker.check(standing(r, Vec3(0, 0, 0.6)), req, res);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.message(), "limb index 7 out of range");
  }
}

TEST(ReachabilityChecker, RefreshAfterMovingAnObstacle) {
  const Robot& r = hrp2();
  Scene scene = flatGround();
  ReachabilityChecker checker(r.v, scene);
  const RootConfiguration q = standing(r, Vec3(0, 0, kHalfSittingHeight));
  const SurfaceFilter legs{0.785398};
  EXPECT_TRUE(checker.limbTouches(0, q, legs));
  // Tilt the floor to vertical (now a wall through the robot's feet).
  scene.setPose("floor", makeIso(Vec3(0, 0, -0.05), Mat3(Eigen::AngleAxisd(1.5707963, Vec3::UnitX()))));
  checker.refresh();
  ReachabilityResult res;
  ReachabilityRequest req;
  req.filters = {legs, legs, legs, legs};
  EXPECT_FALSE(checker.check(q, req, res));
}

// The checker's own BVH traversal must answer exactly as FCL's scene collision queries
// (scene_query.hpp) on the same shapes.
TEST(ReachabilityChecker, AgreesWithFclSceneQueries) {
  const Robot& r = hrp2();
  Scene scene = groundAndSteps();
  scene.add(Obstacle::cylinder("rail", 0.02, 1.0,
                               makeIso(Vec3(1.3, -0.6, 1.1), Mat3(Eigen::AngleAxisd(1.1, Vec3::UnitY())))));
  ReachabilityChecker checker(r.v, scene);
  // The same volumes as FCL objects.
  const std::vector<std::unique_ptr<fcl::CollisionObjectd>> roms = romObjects(r.v);
  SceneQueryData data;
  CollisionRequest contactOnly;
  contactOnly.filter.contactOnly = true;
  CollisionResult res;
  Rng rng(77);
  int touching = 0, colliding = 0;
  for (int i = 0; i < 1500; ++i) {
    RootConfiguration q =
        standing(r, Vec3(rng.uniform(-0.5, 2.5), rng.uniform(-1, 1), rng.uniform(0.1, 1.6)), rng.uniform(-3.14, 3.14));
    q.orientation = Quat(Eigen::AngleAxisd(rng.uniform(-0.5, 0.5), Vec3::UnitX())) * q.orientation;
    q.extraJoints << rng.uniform(-0.7, 0.7), rng.uniform(0, 1);
    for (int k = 0; k < r.v.limbCount(); ++k) {
      auto& o = *roms[static_cast<std::size_t>(k)];
      const Iso3 X = r.v.limbRootPlacement(k, q);
      o.setTransform(fcl::Transform3d(X.matrix()));
      o.computeAABB();
      res.clear();
      const bool fclTouch = collide(scene, o, contactOnly, res, data);
      ASSERT_EQ(checker.limbTouches(k, q), fclTouch) << "limb " << k << " at " << q.position.transpose();
      touching += fclTouch;
    }
    bool fclHit = false;
    const std::vector<TrunkBox> scaled = r.v.trunk().scaled(1.2);
    for (std::size_t b = 0; b < scaled.size(); ++b) {
      fcl::CollisionObjectd o(std::make_shared<fcl::Boxd>(scaled[b].size));
      o.setTransform(fcl::Transform3d((q.placement() * r.v.trunk().boxInRoot(b, q.extraJoints)).matrix()));
      o.computeAABB();
      res.clear();
      fclHit |= collide(scene, o, CollisionRequest{}, res, data);
    }
    ASSERT_EQ(!checker.trunkFree(q, 1.2), fclHit) << q.position.transpose();
    colliding += fclHit;
  }
  EXPECT_GT(touching, 500);
  EXPECT_GT(colliding, 100);
}

// A terrain of more than 4096 triangles is tested in place (filter per triangle, limb volume
// against inner nodes) instead of being merged: the answers equal those on the same triangles
// cut into small tiles (merged path), with and without a surface filter, and FCL's collide().
TEST(ReachabilityChecker, LargeTerrainInPlaceAgreesWithMergedTiles) {
  const Robot& r = hrp2();
  const int n = 80;  // 2 n^2 = 12800 triangles over 4 m x 4 m
  const double step = 4.0 / n;
  auto z = [](double x, double y) { return 0.25 * std::sin(3 * x) * std::cos(2 * y) + 0.1 * std::sin(7 * y); };
  TriangleMesh whole;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      whole.vertices.emplace_back(-1 + step * i, -2 + step * j, z(-1 + step * i, -2 + step * j));
  Scene tiles;
  TriangleMesh tile;
  for (int j = 0; j < n; ++j) {
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 2, d = a + n + 1;
      whole.triangles.emplace_back(a, b, c);
      whole.triangles.emplace_back(a, c, d);
      for (const Vec3i& t : {Vec3i(a, b, c), Vec3i(a, c, d)}) {
        const int base = static_cast<int>(tile.vertices.size());
        for (int k = 0; k < 3; ++k) tile.vertices.push_back(whole.vertices[static_cast<std::size_t>(t[k])]);
        tile.triangles.emplace_back(base, base + 1, base + 2);
      }
    }
    if (j % 8 == 7) {  // 8 rows: 1280 triangles per tile
      tiles.add(Obstacle("tile" + std::to_string(j / 8), tile));
      tile = TriangleMesh();
    }
  }
  Scene terrain;
  terrain.add(Obstacle("terrain", whole));
  ASSERT_GT(terrain.obstacle(0).triangleCount(), 4096u);
  ReachabilityChecker inPlace(r.v, terrain), merged(r.v, tiles);
  SceneQueryData data;
  CollisionRequest contactOnly;
  contactOnly.filter.contactOnly = true;
  CollisionResult res;
  const std::vector<std::unique_ptr<fcl::CollisionObjectd>> roms = romObjects(r.v);
  const SurfaceFilter steepOnly{0.35};  // 20 deg of vertical: part of the bumps only
  Rng rng(91);
  int touching = 0, filteredOut = 0;
  for (int i = 0; i < 600; ++i) {
    const RootConfiguration q =
        standing(r, Vec3(rng.uniform(-0.5, 2.5), rng.uniform(-1.5, 1.5), rng.uniform(0.3, 1.4)), rng.uniform(-3, 3));
    for (int k = 0; k < r.v.limbCount(); ++k) {
      const bool any = inPlace.limbTouches(k, q);
      ASSERT_EQ(any, merged.limbTouches(k, q)) << "limb " << k << " at " << q.position.transpose();
      const bool steep = inPlace.limbTouches(k, q, steepOnly);
      ASSERT_EQ(steep, merged.limbTouches(k, q, steepOnly)) << "limb " << k << " at " << q.position.transpose();
      auto& o = *roms[static_cast<std::size_t>(k)];
      o.setTransform(fcl::Transform3d(r.v.limbRootPlacement(k, q).matrix()));
      o.computeAABB();
      res.clear();
      ASSERT_EQ(any, collide(terrain, o, contactOnly, res, data)) << "limb " << k;
      touching += any;
      filteredOut += any && !steep;
    }
  }
  EXPECT_GT(touching, 300);
  EXPECT_GT(filteredOut, 20);  // 32 with these seeds
}
