// Robot module benchmarks (ctest -L bench runs them briefly; run the binary for real figures):
// whole-body FK, FK + Jacobian of one limb's effector, COM Jacobian, self-collision of the
// reference posture, and the robot's geometry against a 10^5-triangle terrain (FCL directly).
#include <benchmark/benchmark.h>
#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>

#include <cmath>
#include <memory>
#include <string>

#include "acyclic/core/rng.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "acyclic/robot/robot_description.hpp"
#include "acyclic/robot/self_collision.hpp"

using namespace acyclic;

namespace {
const RobotDescription& robot(int which) {
  static const RobotDescription hrp2 = loadRobotDescription(std::string(ACYCLIC_DATA_DIR) + "/robots/hrp2/hrp2.yaml");
  static const RobotDescription hyq = loadRobotDescription(std::string(ACYCLIC_DATA_DIR) + "/robots/hyq/hyq.yaml");
  return which == 0 ? hrp2 : hyq;
}
const char* robotName(int which) { return which == 0 ? "hrp2" : "hyq"; }

void BM_ForwardKinematics(benchmark::State& state) {
  const RobotDescription& d = robot(static_cast<int>(state.range(0)));
  RobotData data(d.model);
  Rng rng(1);
  const VecX q = randomConfiguration(d.model, rng);
  for (auto _ : state) {
    forwardKinematics(d.model, data, q);
    benchmark::DoNotOptimize(data.X_WF.back());
  }
  state.SetLabel(robotName(static_cast<int>(state.range(0))));
}

void BM_LimbFkAndJacobian(benchmark::State& state) {
  const RobotDescription& d = robot(static_cast<int>(state.range(0)));
  const Limb& limb = d.limbs.front();
  RobotData data(d.model);
  Rng rng(2);
  const VecX q = randomConfiguration(d.model, rng);
  Mat6X J(6, d.model.nv());
  for (auto _ : state) {
    forwardKinematics(d.model, data, q);
    frameJacobian(d.model, data, limb.effectorFrame, J, limb.effectorOffset);
    benchmark::DoNotOptimize(J.data());
  }
  state.SetLabel(std::string(robotName(static_cast<int>(state.range(0)))) + " " + limb.name);
}

void BM_ComJacobian(benchmark::State& state) {
  const RobotDescription& d = robot(static_cast<int>(state.range(0)));
  RobotData data(d.model);
  Rng rng(3);
  const VecX q = randomConfiguration(d.model, rng);
  Mat3X Jc(3, d.model.nv());
  forwardKinematics(d.model, data, q);
  for (auto _ : state) {
    comJacobian(d.model, data, Jc);
    benchmark::DoNotOptimize(Jc.data());
  }
  state.SetLabel(robotName(static_cast<int>(state.range(0))));
}

void BM_SelfCollisionReferencePosture(benchmark::State& state) {
  const RobotDescription& d = robot(static_cast<int>(state.range(0)));
  RobotData data(d.model);
  RobotCollisionData cd(d.collision);
  SelfCollisionResult r;
  for (auto _ : state) {
    forwardKinematics(d.model, data, d.defaultConfiguration());
    cd.update(d.model, d.collision, data);
    selfCollision(d.model, d.collision, cd, {}, r);
    benchmark::DoNotOptimize(r.collision);
  }
  state.SetLabel(std::string(robotName(static_cast<int>(state.range(0)))) + " " +
                 std::to_string(d.collision.selfCollisionPairs().size()) + " pairs");
}

// Wavy terrain of 2 * 224^2 = 100352 triangles over 6 x 6 m, amplitude 1 cm.
std::shared_ptr<fcl::BVHModel<fcl::OBBRSSd>> terrain() {
  const int n = 224;
  std::vector<fcl::Vector3d> v;
  std::vector<fcl::Triangle> t;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double x = -3 + 6.0 * i / n, y = -3 + 6.0 * j / n;
      v.emplace_back(x, y, 0.01 * std::sin(7 * x) * std::cos(5 * y));
    }
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const int a = i * (n + 1) + j, b = a + 1, c = a + n + 1, e = c + 1;
      t.emplace_back(a, c, b);
      t.emplace_back(b, c, e);
    }
  auto m = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  m->beginModel(static_cast<int>(t.size()), static_cast<int>(v.size()));
  m->addSubModel(v, t);
  m->endModel();
  m->computeLocalAABB();
  return m;
}

void BM_RobotVsTerrain100k(benchmark::State& state) {
  const RobotDescription& d = robot(static_cast<int>(state.range(0)));
  static const auto mesh = terrain();
  const fcl::CollisionObjectd ground(mesh, Iso3::Identity());
  RobotData data(d.model);
  RobotCollisionData cd(d.collision);
  VecX q = d.defaultConfiguration();
  q[2] += 0.05;  // just above the terrain: every geometry is tested, none collides
  fcl::CollisionRequestd req;
  fcl::CollisionResultd res;
  bool hit = false;
  for (auto _ : state) {
    forwardKinematics(d.model, data, q);
    cd.update(d.model, d.collision, data);
    hit = false;
    for (const auto& o : cd.objects) {
      res.clear();
      fcl::collide(&o, &ground, req, res);
      if (res.isCollision()) {
        hit = true;
        break;
      }
    }
    benchmark::DoNotOptimize(hit);
  }
  if (hit) state.SkipWithError("the robot should be above the terrain");
  state.SetLabel(std::string(robotName(static_cast<int>(state.range(0)))) + " vs " + std::to_string(mesh->num_tris) +
                 " triangles");
}
}  // namespace

BENCHMARK(BM_ForwardKinematics)->Arg(0)->Arg(1);
BENCHMARK(BM_LimbFkAndJacobian)->Arg(0)->Arg(1);
BENCHMARK(BM_ComJacobian)->Arg(0)->Arg(1);
BENCHMARK(BM_SelfCollisionReferencePosture)->Arg(0)->Arg(1);
BENCHMARK(BM_RobotVsTerrain100k)->Arg(0)->Arg(1);
BENCHMARK_MAIN();
