#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>

#include "acyclic/core/rng.hpp"
#include "acyclic/core/se3.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "acyclic/robot/robot_description.hpp"
#include "acyclic/robot/robot_model.hpp"
#include "acyclic/robot/self_collision.hpp"
#include "robot/robot_test_utils.hpp"

// Counting allocator: malloc is interposed (Eigen allocates with malloc, operator new ends in
// malloc too) and forwards to glibc; the allocation-free tests switch counting on around the
// calls under test. Not under AddressSanitizer, which owns malloc (gcc defines
// __SANITIZE_ADDRESS__, clang 14 only answers __has_feature; interposing malloc under clang's
// static ASan runtime aborts the program before main).
#if defined(__SANITIZE_ADDRESS__)
#define ACYCLIC_COUNT_MALLOC 0
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ACYCLIC_COUNT_MALLOC 0
#else
#define ACYCLIC_COUNT_MALLOC 1
#endif
#else
#define ACYCLIC_COUNT_MALLOC 1
#endif
namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace
#if ACYCLIC_COUNT_MALLOC
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* malloc(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) ++g_allocations;
  return __libc_malloc(n);
}
void* calloc(std::size_t n, std::size_t m) {
  if (g_counting.load(std::memory_order_relaxed)) ++g_allocations;
  return __libc_calloc(n, m);
}
void* realloc(void* p, std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) ++g_allocations;
  return __libc_realloc(p, n);
}
}
#endif

using namespace acyclic;
using acyclic::test::dataDir;
using acyclic::test::robotData;

namespace {
constexpr double kPi = 3.14159265358979323846;

Mat3 rotz(double a) { return Eigen::AngleAxisd(a, Vec3::UnitZ()).toRotationMatrix(); }
Mat3 roty(double a) { return Eigen::AngleAxisd(a, Vec3::UnitY()).toRotationMatrix(); }
Mat3 rotx(double a) { return Eigen::AngleAxisd(a, Vec3::UnitX()).toRotationMatrix(); }

void expectPlacement(const Iso3& X, const Vec3& p, const Mat3& R, const char* what) {
  EXPECT_TRUE(X.translation().isApprox(p, 1e-12) || (X.translation() - p).norm() < 1e-12)
      << what << ": " << X.translation().transpose() << " vs " << p.transpose();
  EXPECT_LT((X.linear() - R).norm(), 1e-12) << what;
}
}  // namespace

TEST(Kinematics, ForwardKinematicsMatchesHandComputedPlacements) {
  const RobotModel m = RobotModel::fromUrdf(robotData("simple.urdf"));
  RobotData d(m);
  // Root at (1, 2, 3) yawed by 90 deg; a = 0.5, b = 90 deg, c = 0.2, d = 90 deg.
  VecX q = neutralConfiguration(m);
  const Iso3 X_WR = makeIso(Vec3(1, 2, 3), rotz(kPi / 2));
  setRootPlacement(m, q, X_WR);
  q[7] = 0.5;
  q[8] = kPi / 2;
  q[9] = 0.2;
  q[10] = kPi / 2;
  forwardKinematics(m, d, q);
  // Hand computation in the root frame (see tests/data/robots/simple.urdf):
  //   a_link: at (0, 0.3, 0), Rx(0.5)
  //   b_link: at (0, 0, 0.5), Rz(90)
  //   b_tip:  b_link * (0.2, 0, 0) with Rz(90) -> (0, 0.2, 0.5), Rz(180)
  //   c_link: b_tip * (0.1 + 0.2, 0, 0) -> (-0.3, 0.2, 0.5), Rz(180)
  //   d_link: c_link * (0, 0, -0.3), then Ry(90) -> (-0.3, 0.2, 0.2), Rz(180) Ry(90)
  const auto expectFrame = [&](const char* name, const Vec3& p, const Mat3& R) {
    expectPlacement(d.X_WF[m.frameId(name)], X_WR * p, X_WR.linear() * R, name);
  };
  expectFrame("base", Vec3::Zero(), Mat3::Identity());
  expectFrame("a_link", Vec3(0, 0.3, 0), rotx(0.5));
  expectFrame("b_link", Vec3(0, 0, 0.5), rotz(kPi / 2));
  expectFrame("b_tip", Vec3(0, 0.2, 0.5), rotz(kPi));
  expectFrame("c_link", Vec3(-0.3, 0.2, 0.5), rotz(kPi));
  expectFrame("d_link", Vec3(-0.3, 0.2, 0.2), rotz(kPi) * roty(kPi / 2));
  // The root quaternion is normalised on the fly.
  VecX q2 = q;
  q2.segment<4>(3) *= 3.0;
  RobotData d2(m);
  forwardKinematics(m, d2, q2);
  EXPECT_TRUE(d2.X_WF[5].isApprox(d.X_WF[5], 1e-12));
}

TEST(Kinematics, CenterOfMassMatchesHandSum) {
  const RobotModel m = RobotModel::fromUrdf(robotData("simple.urdf"));
  RobotData d(m);
  forwardKinematics(m, d, neutralConfiguration(m));
  // At q = 0 (see the URDF): 2 kg at (0,0,0.1), 1 at (0,0.3,-0.2), 1 at (0.1,0,0.5),
  // 0.5 at (0.2,0,0.5), 0.5 at (0.2,0.1,0.5), 0.25 at (0.2,0.1,0.1).
  const Vec3 expected = Vec3(0.35, 0.375, 1.025) / 5.25;
  EXPECT_TRUE(centerOfMass(m, d).isApprox(expected, 1e-12)) << centerOfMass(m, d).transpose();
  EXPECT_TRUE(d.com.isApprox(expected, 1e-12));
}

TEST(Kinematics, IntegrateAndDifferenceAreInverse) {
  const RobotModel m = RobotModel::fromUrdf(dataDir("hrp2/hrp2.urdf"));
  Rng rng(7);
  for (int k = 0; k < 20; ++k) {
    const VecX q0 = randomConfiguration(m, rng);
    const VecX q1 = randomConfiguration(m, rng);
    const VecX v = difference(m, q0, q1);
    const VecX q = integrate(m, q0, v, 1.0);
    EXPECT_LT((rootPlacement(m, q).matrix() - rootPlacement(m, q1).matrix()).norm(), 1e-9);
    EXPECT_LT((q.tail(m.nq() - 7) - q1.tail(m.nq() - 7)).norm(), 1e-12);
    EXPECT_TRUE(withinLimits(m, q0));
  }
}

TEST(Kinematics, LimitsHelpers) {
  const RobotModel m = RobotModel::fromUrdf(robotData("simple.urdf"));
  VecX q = neutralConfiguration(m);
  EXPECT_TRUE(withinLimits(m, q));
  q[7] = 1.5;   // a_joint upper 1
  q[9] = -0.1;  // c_joint lower 0
  q[10] = 100;  // continuous: no limits
  EXPECT_FALSE(withinLimits(m, q));
  q.segment<4>(3) = Vec4(0, 0, 0, 2);
  const VecX c = clampToLimits(m, q);
  EXPECT_DOUBLE_EQ(c[7], 1.0);
  EXPECT_DOUBLE_EQ(c[9], 0.0);
  EXPECT_DOUBLE_EQ(c[10], 100);
  EXPECT_DOUBLE_EQ(c[6], 1.0);
  EXPECT_TRUE(withinLimits(m, c));
}

// Finite-difference checks of every Jacobian, on random configurations (fixed seeds).
class JacobianFd : public ::testing::TestWithParam<std::string> {};

TEST_P(JacobianFd, FrameAndComJacobiansMatchFiniteDifferences) {
  const RobotModel m = RobotModel::fromUrdf(dataDir(GetParam()));
  RobotData d(m), dp(m), dm(m);
  Rng rng(42);
  Mat6X J;
  Mat3X Jc;
  const double h = 1e-6;
  double worst = 0, worstCom = 0;
  for (int trial = 0; trial < 5; ++trial) {
    const VecX q = randomConfiguration(m, rng);
    forwardKinematics(m, d, q);
    comJacobian(m, d, Jc);
    Mat3X JcFd(3, m.nv());
    for (int f = 0; f < m.nframes(); ++f) {
      const Vec3 offset(rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2), rng.uniform(-0.2, 0.2));
      frameJacobian(m, d, f, J, offset);
      for (int i = 0; i < m.nv(); ++i) {
        VecX e = VecX::Zero(m.nv());
        e[i] = h;
        forwardKinematics(m, dp, integrate(m, q, e));
        forwardKinematics(m, dm, integrate(m, q, -e));
        const Vec3 lin = (dp.X_WF[f] * offset - dm.X_WF[f] * offset) / (2 * h);
        const Vec3 ang = logSO3(dp.X_WF[f].linear() * dm.X_WF[f].linear().transpose()) / (2 * h);
        worst = std::max(worst, (J.col(i).head<3>() - lin).norm());
        worst = std::max(worst, (J.col(i).tail<3>() - ang).norm());
        if (f == 0) JcFd.col(i) = (centerOfMass(m, dp) - centerOfMass(m, dm)) / (2 * h);
      }
    }
    worstCom = std::max(worstCom, (Jc - JcFd).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-6);
  EXPECT_LT(worstCom, 1e-6);
}

INSTANTIATE_TEST_SUITE_P(Robots, JacobianFd, ::testing::Values("hrp2/hrp2.urdf", "hyq/hyq.urdf"),
                         [](const auto& test) { return test.param.substr(0, test.param.find('/')); });

TEST(Kinematics, PrismaticAndFixedBaseJacobiansMatchFiniteDifferences) {
  UrdfOptions o;
  o.floatingBase = false;
  for (bool floating : {false, true}) {
    o.floatingBase = floating;
    const RobotModel m = RobotModel::fromUrdf(robotData("simple.urdf"), o);
    RobotData d(m), dp(m), dm(m);
    Rng rng(3);
    Mat6X J;
    const VecX q = randomConfiguration(m, rng);
    forwardKinematics(m, d, q);
    const int f = m.frameId("d_link");
    frameJacobian(m, d, f, J, Vec3(0.1, -0.1, 0.05));
    for (int i = 0; i < m.nv(); ++i) {
      VecX e = VecX::Zero(m.nv());
      e[i] = 1e-6;
      forwardKinematics(m, dp, integrate(m, q, e));
      forwardKinematics(m, dm, integrate(m, q, -e));
      const Vec3 p = Vec3(0.1, -0.1, 0.05);
      EXPECT_LT((J.col(i).head<3>() - (dp.X_WF[f] * p - dm.X_WF[f] * p) / 2e-6).norm(), 1e-6);
    }
  }
}

TEST(Kinematics, RepeatedCallsDoNotAllocate) {
  if (!ACYCLIC_COUNT_MALLOC) GTEST_SKIP() << "malloc is owned by the sanitizer";
  const RobotModel m = RobotModel::fromUrdf(dataDir("hrp2/hrp2.urdf"));
  RobotData d(m);
  Rng rng(1);
  const VecX q = randomConfiguration(m, rng);
  Mat6X J(6, m.nv());
  Mat3X Jc(3, m.nv());
  const int f = m.frameId("RLEG_LINK5");
  forwardKinematics(m, d, q);  // warm-up
  g_allocations = 0;
  g_counting = true;
  for (int k = 0; k < 10; ++k) {
    forwardKinematics(m, d, q);
    frameJacobian(m, d, f, J, Vec3(0, 0, -0.105));
    centerOfMass(m, d);
    comJacobian(m, d, Jc);
  }
  g_counting = false;
  EXPECT_EQ(g_allocations.load(), 0);
  // The counter works: a heap allocation is seen.
  g_counting = true;
  VecX tmp = VecX::Zero(m.nq());
  g_counting = false;
  EXPECT_GT(g_allocations.load(), 0);
  EXPECT_EQ(tmp.size(), m.nq());
}

TEST(Kinematics, CollisionUpdateAndSelfCollisionDoNotAllocate) {
  if (!ACYCLIC_COUNT_MALLOC) GTEST_SKIP() << "malloc is owned by the sanitizer";
  for (const char* robot : {"hrp2/hrp2.yaml", "hyq/hyq.yaml"}) {
    const RobotDescription d = loadRobotDescription(dataDir(robot));
    RobotData data(d.model);
    RobotCollisionData cd(d.collision);
    SelfCollisionResult r;
    const std::vector<int> arm = d.collision.geometriesOfJoints(d.limbs[0].joints);
    SelfCollisionRequest subset;
    subset.geometries = &arm;
    forwardKinematics(d.model, data, d.defaultConfiguration());
    cd.update(d.model, d.collision, data);
    selfCollision(d.model, d.collision, cd, {}, r);  // warm-up
    g_allocations = 0;
    g_counting = true;
    for (int k = 0; k < 5; ++k) {
      forwardKinematics(d.model, data, d.defaultConfiguration());
      cd.update(d.model, d.collision, data);
      selfCollision(d.model, d.collision, cd, {}, r);
      selfCollision(d.model, d.collision, cd, subset, r);
    }
    g_counting = false;
    EXPECT_EQ(g_allocations.load(), 0) << robot;
    EXPECT_FALSE(r.collision);
  }
}
