#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>

#include "acyclic/core/error.hpp"
#include "acyclic/core/files.hpp"
#include "acyclic/core/se3.hpp"
#include "acyclic/reachability/rom_builder.hpp"
#include "acyclic/robot/kinematics.hpp"

using namespace acyclic;

namespace {
const RobotDescription& hyq() {
  static const RobotDescription d = loadRobotDescription(ACYCLIC_DATA_DIR "/robots/hyq/hyq.yaml");
  return d;
}
const RobotDescription& hrp2Description() {
  static const RobotDescription d = loadRobotDescription(ACYCLIC_DATA_DIR "/robots/hrp2/hrp2.yaml");
  return d;
}
std::string tempDir(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() / ("acyclic_test_rom_" + name + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  return p.string();
}
}  // namespace

TEST(RomBuilder, EverySampleInsideHullAndRomInsideHull) {
  RomParameters p;
  p.samples = 5000;
  p.convergence = 0;  // uniform only: exactly `samples` valid configurations
  p.seed = 3;
  for (const RobotDescription* d : {&hyq(), &hrp2Description()}) {
    for (int k = 0; k < static_cast<int>(d->limbs.size()); ++k) {
      SCOPED_TRACE(d->name + " " + d->limbs[static_cast<std::size_t>(k)].name);
      const RomBuildResult r = buildRom(*d, k, p);
      ASSERT_EQ(static_cast<long>(r.points.size()), p.samples);
      EXPECT_GE(r.attempts, p.samples);
      EXPECT_EQ(r.attempts - r.rejected, p.samples);
      for (const auto& x : r.points) ASSERT_TRUE(r.hull.contains(x, 1e-9));
      EXPECT_LE(r.rom.faceCount(), 38);
      for (const auto& v : r.rom.mesh.vertices) EXPECT_TRUE(r.hull.contains(v, 1e-9));
      EXPECT_LE(r.rom.volume(), r.hull.volume() + 1e-12);
      EXPECT_GT(r.rom.volume(), 0.3 * r.hull.volume());
      std::printf("%s %s: attempts %ld rejected %ld hull %d faces vol %.4f rom %d faces vol %.4f  %.2f s\n",
                  d->name.c_str(), r.limb.c_str(), r.attempts, r.rejected, r.hull.faceCount(), r.hull.volume(),
                  r.rom.faceCount(), r.rom.volume(), r.seconds);
    }
  }
}

TEST(RomBuilder, DeterministicForAFixedSeed) {
  RomParameters p;
  p.samples = 6000;
  p.firstCheckpoint = 1024;  // refinement rounds run too
  p.seed = 9;
  const RomBuildResult a = buildRom(hyq(), 0, p), b = buildRom(hyq(), 0, p);
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i) ASSERT_EQ(a.points[i], b.points[i]);
  ASSERT_EQ(a.rom.mesh.vertices.size(), b.rom.mesh.vertices.size());
  for (std::size_t i = 0; i < a.rom.mesh.vertices.size(); ++i)
    EXPECT_EQ(a.rom.mesh.vertices[i], b.rom.mesh.vertices[i]);
  p.seed = 10;
  const RomBuildResult c = buildRom(hyq(), 0, p);
  EXPECT_NE(a.points[0], c.points[0]);
}

TEST(RomBuilder, EffectorPointsMatchForwardKinematicsInTheLimbRootFrame) {
  // With the reference posture's leg joints the sampled point formula gives the FK foot.
  const RobotDescription& d = hyq();
  const Limb& limb = d.limbs[0];
  RobotData data(d.model);
  VecX q = d.defaultConfiguration();
  forwardKinematics(d.model, data, q);
  const Joint& J = d.model.joint(limb.rootJoint);
  const Iso3 X_WL = data.X_WJ[static_cast<std::size_t>(J.parent)] * J.X_PJ;
  const Vec3 p_L = X_WL.inverse() * framePoint(data, limb.effectorFrame, limb.effectorOffset);
  // The standing foot is about 0.58 m below the hip, inside the ROM built from the URDF.
  RomParameters p;
  p.samples = 20000;
  const RomBuildResult r = buildRom(d, 0, p);
  EXPECT_TRUE(r.hull.contains(p_L, 1e-3)) << p_L.transpose();
  EXPECT_NEAR(p_L.norm(), 0.6, 0.1);
}

TEST(RomBuilder, BadParametersNameTheField) {
  RomParameters p;
  p.samples = 0;
  try {
    buildRom(hyq(), 0, p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "samples");
    EXPECT_EQ(e.message(), "expected a number of samples > 0, got 0");
  }
  p.samples = 10;
  p.faces = 3;
  try {
    buildRom(hyq(), 0, p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "faces");
  }
}

TEST(RomCache, BuildsThenHitsAndRebuildsCorruptOrStaleFiles) {
  const std::string dir = tempDir("cache");
  RomParameters p;
  p.samples = 2000;
  p.seed = 4;
  const std::string key = romCacheKey(hyq(), 1, p);
  EXPECT_EQ(key.size(), 16u);
  const std::string file = dir + "/" + key + ".obj";
  EXPECT_FALSE(fileExists(file));
  const ConvexPolytope built = loadOrBuildRom(hyq(), 1, p, dir);
  ASSERT_TRUE(fileExists(file));
  EXPECT_LE(built.faceCount(), 38);
  // A cache hit gives the same polytope as the fresh build (both read back from the file).
  const ConvexPolytope hit = loadOrBuildRom(hyq(), 1, p, dir);
  ASSERT_EQ(hit.mesh.vertices.size(), built.mesh.vertices.size());
  for (std::size_t i = 0; i < hit.mesh.vertices.size(); ++i) EXPECT_EQ(hit.mesh.vertices[i], built.mesh.vertices[i]);
  // Corrupt file: rebuilt, same result.
  writeFileAtomic(file, "v 0 0 0\nthis is not an obj\n");
  const ConvexPolytope rebuilt = loadOrBuildRom(hyq(), 1, p, dir);
  ASSERT_EQ(rebuilt.mesh.vertices.size(), built.mesh.vertices.size());
  for (std::size_t i = 0; i < rebuilt.mesh.vertices.size(); ++i) {
    EXPECT_EQ(rebuilt.mesh.vertices[i], built.mesh.vertices[i]);
  }
  // Other parameters: another key, another file.
  RomParameters p2 = p;
  p2.faces = 20;
  EXPECT_NE(romCacheKey(hyq(), 1, p2), key);
  EXPECT_NE(romCacheKey(hyq(), 0, p), key);
  p2.seed = 5;
  p2.faces = 38;
  EXPECT_NE(romCacheKey(hyq(), 1, p2), key);
  const ConvexPolytope other = loadOrBuildRom(hyq(), 1, p2, dir);
  EXPECT_TRUE(fileExists(dir + "/" + romCacheKey(hyq(), 1, p2) + ".obj"));
  // Each cached mesh has its description (kind, robot, limb) for `acyclic cache list`.
  EXPECT_NE(readFile(dir + "/" + key + ".meta").find("kind rom\nrobot hyq\nlimb rf\n"), std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(RomBuilder, ConvergesBeforeTheSampleCapAndCoversTheReference) {
  // The default (refinement until a round grows the hull by < 1 %) stops long before the cap
  // and covers at least 97 % of a reference hull of many more uniform samples (10^6 in
  // docs/reachability.md; 2 10^5 here to keep the test short).
  RomParameters p;
  for (const auto& [d, k] : {std::pair<const RobotDescription*, int>{&hyq(), 0}, {&hrp2Description(), 2}}) {
    SCOPED_TRACE(d->name + " " + d->limbs[static_cast<std::size_t>(k)].name);
    const RomBuildResult r = buildRom(*d, k, p);
    EXPECT_TRUE(r.converged);
    EXPECT_LT(static_cast<long>(r.points.size()), p.samples / 3);  // HRP-2's arm: 26 424 with the push
    for (std::size_t i = 1; i < r.checkpoints.size(); ++i) {
      EXPECT_GT(r.checkpoints[i].first, r.checkpoints[i - 1].first);
      EXPECT_GE(r.checkpoints[i].second, r.checkpoints[i - 1].second - 1e-12);
    }
    for (const auto& x : r.points) ASSERT_TRUE(r.hull.contains(x, 1e-9));
    ConvexPolytope reference;
    const double c = romCoverage(*d, k, p, r, 200000, &reference);
    std::printf("%s: %zu samples, coverage %.4f of a 2e5-sample reference\n", r.limb.c_str(), r.points.size(), c);
    EXPECT_GE(c, 0.97);
    EXPECT_LE(c, 1.0);
    // The measure itself: the reference covers itself, a hull of the first 500 uniform samples much less.
    EXPECT_NEAR(hullCoverage(reference, reference), 1.0, 1e-6);
    const std::vector<Vec3> few(r.points.begin(), r.points.begin() + 500);
    EXPECT_LT(hullCoverage(convexHull(few), reference), 0.9);
  }
}

TEST(RomBuilder, SupportPushOnlyAddsPointsAndSkipsShortLimbs) {
  // HRP-2's right leg (6 joints) is pushed: the points of the build without the push come first,
  // unchanged (the push draws nothing from the random stream), the hull only grows, and more
  // than a little. HyQ's legs (3 joints) are below supportMinJoints: the same build either way.
  RomParameters with, without;
  without.supportDirections = 0;
  {
    const RomBuildResult a = buildRom(hrp2Description(), 0, without), b = buildRom(hrp2Description(), 0, with);
    ASSERT_GT(b.points.size(), a.points.size());
    for (std::size_t i = 0; i < a.points.size(); ++i) ASSERT_EQ(a.points[i], b.points[i]) << i;
    for (const auto& x : a.points) ASSERT_TRUE(b.hull.contains(x, 1e-9));
    for (const auto& x : b.points) ASSERT_TRUE(b.hull.contains(x, 1e-9));
    EXPECT_TRUE(b.converged);
    EXPECT_GT(b.hull.volume(), 1.02 * a.hull.volume());
    EXPECT_LE(b.rom.faceCount(), 38);
    std::printf("hrp2 rleg: %zu -> %zu samples, hull %.4f -> %.4f m^3\n", a.points.size(), b.points.size(),
                a.hull.volume(), b.hull.volume());
  }
  ASSERT_LT(static_cast<int>(hyq().limbs[0].joints.size()), with.supportMinJoints);
  const RomBuildResult a = buildRom(hyq(), 0, without), b = buildRom(hyq(), 0, with);
  EXPECT_EQ(a.points, b.points);
  EXPECT_EQ(a.hull.volume(), b.hull.volume());
  // Part of the cache key, so volumes built before the push are rebuilt.
  EXPECT_NE(romCacheKey(hrp2Description(), 0, with), romCacheKey(hrp2Description(), 0, without));
}

TEST(RomBuilder, CoverageOfKnownPolytopes) {
  const ConvexPolytope a = convexHull(makeBoxMesh(Vec3(1, 1, 1)).vertices);
  TriangleMesh shifted = makeBoxMesh(Vec3(1, 1, 1));
  shifted.transform(makeIso(Vec3(0.5, 0, 0)));
  const ConvexPolytope b = convexHull(shifted.vertices);
  EXPECT_NEAR(hullCoverage(a, b), 0.5, 1e-9);
  EXPECT_NEAR(intersectConvexPolytopes(a, b).volume(), 0.5, 1e-9);
  shifted.transform(makeIso(Vec3(2, 0, 0)));
  EXPECT_EQ(hullCoverage(a, convexHull(shifted.vertices)), 0.0);
  const ConvexPolytope small = convexHull(makeBoxMesh(Vec3(0.5, 0.5, 0.5)).vertices);
  EXPECT_NEAR(hullCoverage(small, a), 0.125, 1e-9);
  EXPECT_NEAR(hullCoverage(a, small), 1.0, 1e-9);
}

TEST(RomBuilder, AStoppedBuildThrowsInterruptedAndCachesNothing) {
  const std::string dir = tempDir("stop");
  RomParameters p;
  p.samples = 50000;
  p.convergence = 0;
  std::atomic<int> polls{0};
  p.stop = TerminationCondition([&polls]() { return ++polls > 100; });  // after ~1600 draws
  try {
    loadOrBuildRom(hyq(), 0, p, dir);
    FAIL() << "not interrupted";
  } catch (const Interrupted& e) {
    EXPECT_NE(std::string(e.what()).find("rom lf: stopped after"), std::string::npos) << e.what();
  }
  // Nothing in the cache folder: no mesh, no description, no temporary file.
  std::error_code ec;
  if (std::filesystem::exists(dir, ec)) {
    EXPECT_TRUE(std::filesystem::is_empty(dir, ec)) << std::filesystem::directory_iterator(dir)->path();
  }
  // A deadline in the past stops at once; without the condition the same build completes.
  p.samples = 2000;
  p.stop = TerminationCondition::after(0.0);
  EXPECT_THROW(buildRom(hyq(), 0, p), Interrupted);
  p.stop = TerminationCondition();
  EXPECT_EQ(static_cast<long>(buildRom(hyq(), 0, p).points.size()), 2000);
  std::filesystem::remove_all(dir);
}

TEST(RomCache, KeyedByContentNotByNames) {
  RobotDescription renamed = hyq();
  renamed.name = "another_name";
  renamed.limbs[1].name = "front_right";
  RomParameters p;
  EXPECT_EQ(romCacheKey(renamed, 1, p), romCacheKey(hyq(), 1, p));
  EXPECT_EQ(robotContentHash(renamed), robotContentHash(hyq()));
  EXPECT_NE(robotContentHash(hrp2Description()), robotContentHash(hyq()));
  // The limb definition and result-changing parameters are in the key.
  renamed.limbs[1].effectorOffset.z() -= 0.01;
  EXPECT_NE(romCacheKey(renamed, 1, p), romCacheKey(hyq(), 1, p));
  RomParameters q = p;
  q.convergence = 0.02;
  EXPECT_NE(romCacheKey(hyq(), 1, q), romCacheKey(hyq(), 1, p));
  q = p;
  q.meshTest = MeshTest::Hull;
  EXPECT_NE(romCacheKey(hyq(), 1, q), romCacheKey(hyq(), 1, p));
  q = p;
  q.progress = true;
  q.stop = TerminationCondition::after(5.0);
  EXPECT_EQ(romCacheKey(hyq(), 1, q), romCacheKey(hyq(), 1, p));
}

TEST(RomCache, UserMeshIsLoadedAsItsConvexHull) {
  const std::string dir = tempDir("user");
  std::filesystem::create_directories(dir);
  TriangleMesh box = makeBoxMesh(Vec3(0.4, 0.4, 0.6));
  box.transform(makeIso(Vec3(0, 0, -0.4)));
  saveMesh(box, dir + "/rom.stl");
  const ConvexPolytope rom = loadRomMesh(dir + "/rom.stl");
  EXPECT_EQ(rom.vertexCount(), 8);
  EXPECT_NEAR(rom.volume(), 0.4 * 0.4 * 0.6, 1e-6);
  EXPECT_TRUE(rom.contains(Vec3(0, 0, -0.4)));
  RobotDescription d = hyq();
  d.limbs[2].romPath = dir + "/rom.stl";
  const ConvexPolytope viaCache = loadOrBuildRom(d, 2, RomParameters{}, dir);
  EXPECT_EQ(viaCache.vertexCount(), 8);
  try {
    loadRomMesh(dir + "/missing.obj");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), dir + "/missing.obj");
    EXPECT_EQ(e.message(), "mesh file not found");
  }
  std::filesystem::remove_all(dir);
}

TEST(RomCli, WritesMeshesAndRejectsBadInputWithExitCode2) {
  const std::string cli = ACYCLIC_CLI_PATH;
  if (!fileExists(cli)) GTEST_SKIP() << "CLI not built: " << cli;
  const std::string dir = tempDir("cli");
  const std::string robot = std::string(ACYCLIC_DATA_DIR) + "/robots/hyq/hyq.yaml";
  const std::string err = dir + ".err";
  auto run = [&](const std::string& args) {
    const int status = std::system((cli + " rom " + robot + " " + args + " 2>" + err + " >/dev/null").c_str());
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  EXPECT_EQ(run("--limb lh --samples 2000 --faces 20 --seed 3 -o " + dir + " --format stl"), 0);
  const ConvexPolytope lh = loadRomMesh(dir + "/lh.stl");
  EXPECT_LE(lh.faceCount(), 20);
  EXPECT_EQ(run("--limb tail -o " + dir), 2);
  EXPECT_NE(readFile(err).find("--limb: unknown limb 'tail'"), std::string::npos) << readFile(err);
  EXPECT_EQ(run("--samples 0 -o " + dir), 2);
  EXPECT_NE(readFile(err).find("--samples: expected a number of samples > 0"), std::string::npos);
  EXPECT_EQ(run("--faces 3 -o " + dir), 2);
  EXPECT_NE(readFile(err).find("--faces: expected at least 4 faces"), std::string::npos);
  std::filesystem::remove_all(dir);
  std::filesystem::remove(err);
}
