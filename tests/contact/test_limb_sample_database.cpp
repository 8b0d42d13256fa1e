// The limb sample database: valid samples, heuristic inputs, memory budget, octree index and
// the binary cache (round trip, stale and corrupt files rebuilt).
#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include <atomic>
#include <filesystem>
#include <fstream>

#include "acyclic/contact/limb_sample_database.hpp"
#include "acyclic/core/error.hpp"
#include "acyclic/core/files.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "acyclic/robot/self_collision.hpp"
#include "contact/contact_test_utils.hpp"

using namespace acyclic;
namespace fs = std::filesystem;

namespace {
SampleDatabaseParameters small(long n = 500, std::uint64_t seed = 5) {
  SampleDatabaseParameters p;
  p.samples = n;
  p.seed = seed;
  p.resolution = 0.04;
  p.progress = false;
  return p;
}

std::string tempDir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("acyclic_contact_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}
}  // namespace

TEST(LimbSampleDatabase, SamplesAreValidAndMatchTheRobot) {
  const RobotDescription& d = test::hrp2();
  const int li = d.limbIndex("rleg");
  const Limb& limb = d.limbs[static_cast<std::size_t>(li)];
  const LimbSampleDatabase db = LimbSampleDatabase::build(d, li, small(300));
  ASSERT_EQ(db.size(), 300);
  EXPECT_EQ(db.jointCount(), 6);
  EXPECT_GE(db.attempts(), 300);
  RobotData data(d.model);
  RobotCollisionData cdata(d.collision);
  LimbChain chain(d.model, limb);
  std::vector<int> bodies;
  for (int j = 1; j < d.model.njoints(); ++j)
    if (d.model.isAncestor(limb.rootJoint, j)) bodies.push_back(j);
  const std::vector<int> geoms = d.collision.geometriesOfJoints(bodies);
  SelfCollisionRequest sreq;
  sreq.geometries = &geoms;
  SelfCollisionResult sres;
  Mat6X J;
  for (int i = 0; i < db.size(); i += 7) {
    VecX q = d.defaultConfiguration();
    LimbVector ql;
    db.joints(i, ql);
    EXPECT_TRUE(chain.withinLimits(ql, 0.0));
    chain.set(ql, q);
    forwardKinematics(d.model, data, q);
    cdata.update(d.model, d.collision, data);
    selfCollision(d.model, d.collision, cdata, sreq, sres);
    EXPECT_FALSE(sres.collision) << i;
    // Contact point in the limb-root frame.
    const Joint& root = d.model.joint(limb.rootJoint);
    const Iso3 X_WL = data.X_WJ[static_cast<std::size_t>(root.parent)] * root.X_PJ;
    const Vec3 pL = X_WL.inverse() * framePoint(data, limb.effectorFrame, limb.effectorOffset);
    EXPECT_LT((db.position(i) - pL).norm(), 1e-9);
    // Heuristic inputs from the robot module's Jacobian (position rows, limb columns).
    frameJacobian(d.model, data, limb.effectorFrame, J, limb.effectorOffset);
    Eigen::Matrix<double, 3, Eigen::Dynamic> Jp(3, db.jointCount());
    for (int k = 0; k < db.jointCount(); ++k)
      Jp.col(k) = X_WL.linear().transpose() * J.block<3, 1>(0, limb.vIndices[k]);
    const Mat3 A = Jp * Jp.transpose();
    EXPECT_LT((db.jjt(i) - A).norm(), 1e-9);
    EXPECT_NEAR(db.manipulability(i), std::sqrt(A.determinant()), 1e-9);
  }
}

TEST(LimbSampleDatabase, OctreeIndexesEverySampleOnce) {
  const LimbSampleDatabase& db = test::database(test::hyq(), "lf", 2000, 0.03);
  int total = 0;
  std::vector<int> seen(static_cast<std::size_t>(db.size()), 0);
  for (auto it = db.octree().begin_leafs(); it != db.octree().end_leafs(); ++it) {
    EXPECT_EQ(it.getDepth(), 16u);
    EXPECT_TRUE(db.octree().isNodeOccupied(*it));
    int s = -1;
    const int n = db.voxelSamples(it.getKey(), &s);
    EXPECT_GT(n, 0);
    for (int i = s; i < s + n; ++i) {
      ++seen[static_cast<std::size_t>(i)];
      EXPECT_EQ(db.octree().coordToKey(db.position(i).x(), db.position(i).y(), db.position(i).z()), it.getKey());
    }
    total += n;
  }
  EXPECT_EQ(total, db.size());
  for (int v : seen) EXPECT_EQ(v, 1);
  EXPECT_EQ(static_cast<int>(db.octree().getNumLeafNodes()), db.voxelCount());
}

TEST(LimbSampleDatabase, MemoryWithinFiveMegabytesPerLimbAtTenThousandSamples) {
  for (const auto* d : {&test::hrp2(), &test::hyq()}) {
    for (const Limb& limb : d->limbs) {
      const LimbSampleDatabase& db = test::database(*d, limb.name, 10000, 0.03);
      EXPECT_EQ(db.size(), 10000);
      EXPECT_LE(db.memoryBytes(), 5u * 1024 * 1024) << d->name << "/" << limb.name;
      RecordProperty(d->name + "_" + limb.name + "_bytes", static_cast<int>(db.memoryBytes()));
    }
  }
}

TEST(LimbSampleDatabase, SameSeedSameSamples) {
  const RobotDescription& d = test::hyq();
  const LimbSampleDatabase a = LimbSampleDatabase::build(d, 0, small(200, 9));
  const LimbSampleDatabase b = LimbSampleDatabase::build(d, 0, small(200, 9));
  const LimbSampleDatabase c = LimbSampleDatabase::build(d, 0, small(200, 10));
  EXPECT_TRUE(a == b);
  EXPECT_FALSE(a == c);
  EXPECT_NE(a.key(), c.key());
}

TEST(LimbSampleDatabase, BadParametersNameTheField) {
  SampleDatabaseParameters p = small();
  p.samples = 0;
  try {
    LimbSampleDatabase::build(test::hyq(), 0, p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "samples: expected a number of samples > 0, got 0");
  }
  p = small();
  p.resolution = -1;
  try {
    LimbSampleDatabase::build(test::hyq(), 0, p);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "resolution");
    EXPECT_NE(e.message().find("expected an octree resolution > 0"), std::string::npos);
  }
}

TEST(SampleCache, RoundTripsBitExactly) {
  const LimbSampleDatabase db = LimbSampleDatabase::build(test::hrp2(), 2, small(400));
  const std::string bytes = db.serialize();
  const LimbSampleDatabase back = LimbSampleDatabase::deserialize(bytes, db.key());
  EXPECT_TRUE(back == db);
  EXPECT_EQ(back.serialize(), bytes);
  EXPECT_EQ(back.voxelCount(), db.voxelCount());
  EXPECT_EQ(back.octree().getNumLeafNodes(), db.octree().getNumLeafNodes());
}

TEST(SampleCache, DetectsStaleTruncatedAndCorruptFiles) {
  const LimbSampleDatabase db = LimbSampleDatabase::build(test::hyq(), 1, small(300));
  const std::string bytes = db.serialize();
  auto message = [&](const std::string& b, std::uint64_t key) {
    try {
      LimbSampleDatabase::deserialize(b, key, "f.samples");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message(bytes, db.key() ^ 1).find("f.samples: stale sample database"), std::string::npos);
  EXPECT_NE(message(bytes.substr(0, bytes.size() - 100), db.key()).find("f.samples: truncated"), std::string::npos);
  EXPECT_NE(message(bytes.substr(0, 10), db.key()).find("truncated"), std::string::npos);
  std::string flipped = bytes;
  flipped[bytes.size() / 2] ^= 0x40;
  EXPECT_NE(message(flipped, db.key()).find("f.samples: corrupt sample database (checksum mismatch)"),
            std::string::npos);
  std::string magic = bytes;
  magic[0] = 'X';
  EXPECT_NE(message(magic, db.key()).find("bad magic"), std::string::npos);
}

TEST(SampleCache, LoadOrBuildRebuildsBadFiles) {
  const RobotDescription& d = test::hyq();
  const std::string dir = tempDir("cache");
  const SampleDatabaseParameters p = small(300);
  SampleCacheStatus st;
  const LimbSampleDatabase built = loadOrBuildSampleDatabase(d, 2, p, dir, &st);
  EXPECT_FALSE(st.fromCache);
  EXPECT_TRUE(st.rebuildReason.empty());
  ASSERT_TRUE(fs::exists(st.path));
  EXPECT_EQ(fs::path(st.path).parent_path().string(), dir);
  const LimbSampleDatabase hit = loadOrBuildSampleDatabase(d, 2, p, dir, &st);
  EXPECT_TRUE(st.fromCache);
  EXPECT_TRUE(hit == built);

  // Truncated file: rebuilt, and the rewritten file is valid again.
  const std::string bytes = readFile(st.path);
  writeFileAtomic(st.path, bytes.substr(0, bytes.size() / 2));
  const LimbSampleDatabase rebuilt = loadOrBuildSampleDatabase(d, 2, p, dir, &st);
  EXPECT_FALSE(st.fromCache);
  EXPECT_NE(st.rebuildReason.find("truncated"), std::string::npos) << st.rebuildReason;
  EXPECT_TRUE(rebuilt == built);
  EXPECT_EQ(readFile(st.path), bytes);

  // A file of other parameters under this key's name: stale, rebuilt.
  const LimbSampleDatabase other = LimbSampleDatabase::build(d, 2, small(300, 77));
  writeFileAtomic(st.path, other.serialize());
  loadOrBuildSampleDatabase(d, 2, p, dir, &st);
  EXPECT_FALSE(st.fromCache);
  EXPECT_NE(st.rebuildReason.find("stale sample database"), std::string::npos) << st.rebuildReason;
  EXPECT_EQ(readFile(st.path), bytes);
  fs::remove_all(dir);
}

TEST(SampleCache, KeyDependsOnEveryInput) {
  const RobotDescription& d = test::hrp2();
  const SampleDatabaseParameters p = small();
  const std::uint64_t k = sampleDatabaseKey(d, 0, p);
  SampleDatabaseParameters q = p;
  q.samples += 1;
  EXPECT_NE(sampleDatabaseKey(d, 0, q), k);
  q = p;
  q.seed += 1;
  EXPECT_NE(sampleDatabaseKey(d, 0, q), k);
  q = p;
  q.resolution = 0.02;
  EXPECT_NE(sampleDatabaseKey(d, 0, q), k);
  EXPECT_NE(sampleDatabaseKey(d, 1, p), k);
  RobotDescription copy = loadRobotDescription(d.file);
  copy.limbs[0].effectorOffset.z() += 0.001;
  EXPECT_NE(sampleDatabaseKey(copy, 0, p), k);
  EXPECT_EQ(sampleDatabaseKey(d, 0, p), k);
}

TEST(SampleCache, KeyedByContentARenamedRobotOrLimbHitsTheCache) {
  const std::string dir = tempDir("renamed");
  const SampleDatabaseParameters p = small(300);
  SampleCacheStatus st;
  const LimbSampleDatabase built = loadOrBuildSampleDatabase(test::hyq(), 2, p, dir, &st);
  EXPECT_FALSE(st.fromCache);
  EXPECT_NE(readFile(fs::path(st.path).replace_extension(".meta").string()).find("kind samples\nrobot hyq\nlimb lh"),
            std::string::npos);
  RobotDescription renamed = loadRobotDescription(test::hyq().file);
  renamed.name = "hyq_renamed";
  renamed.limbs[2].name = "left_hind";
  EXPECT_EQ(sampleDatabaseKey(renamed, 2, p), sampleDatabaseKey(test::hyq(), 2, p));
  const LimbSampleDatabase hit = loadOrBuildSampleDatabase(renamed, 2, p, dir, &st);
  EXPECT_TRUE(st.fromCache) << st.rebuildReason;
  EXPECT_EQ(hit.limbName(), "left_hind");
  EXPECT_EQ(hit.size(), built.size());
  for (int i = 0; i < hit.size(); ++i) ASSERT_EQ(hit.position(i), built.position(i));
  fs::remove_all(dir);
}

TEST(SampleCache, AnInterruptedBuildLeavesNothingInTheCache) {
  const std::string dir = tempDir("interrupted");
  SampleDatabaseParameters p = small(5000);
  std::atomic<int> polls{0};
  p.stop = TerminationCondition([&polls]() { return ++polls > 50; });
  EXPECT_THROW(loadOrBuildSampleDatabase(test::hyq(), 0, p, dir), Interrupted);
  std::error_code ec;
  if (fs::exists(dir, ec)) {
    EXPECT_TRUE(fs::is_empty(dir, ec));
  }
  // The next run (no condition) builds and caches it whole.
  p.stop = TerminationCondition();
  SampleCacheStatus st;
  EXPECT_EQ(loadOrBuildSampleDatabase(test::hyq(), 0, p, dir, &st).size(), 5000);
  EXPECT_FALSE(st.fromCache);
  loadOrBuildSampleDatabase(test::hyq(), 0, p, dir, &st);
  EXPECT_TRUE(st.fromCache);
  // Loading a cached file is stopped too (a 10^6-sample file takes half a second), and the file
  // is neither rebuilt nor removed: it is loaded whole by the next run.
  std::atomic<int> loadPolls{0};
  p.stop = TerminationCondition([&loadPolls]() { return ++loadPolls > 1; });
  EXPECT_THROW(loadOrBuildSampleDatabase(test::hyq(), 0, p, dir, &st), Interrupted);
  EXPECT_EQ(loadPolls.load(), 2);
  p.stop = TerminationCondition();
  EXPECT_EQ(loadOrBuildSampleDatabase(test::hyq(), 0, p, dir, &st).size(), 5000);
  EXPECT_TRUE(st.fromCache);
  const std::string bytes = readFile(st.path);
  EXPECT_THROW(LimbSampleDatabase::deserialize(bytes, 0, "f.samples", TerminationCondition([]() { return true; })),
               Interrupted);
  fs::remove_all(dir);
}
