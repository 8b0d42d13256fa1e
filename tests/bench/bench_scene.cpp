// Scene query benchmarks on a 10^5-triangle height field (one mesh obstacle, 224 x 224 cells,
// 100352 triangles over 10 m x 10 m): collision and distance of a box, robot-vs-scene
// collision (HRP-2's collision geometry when data/robots/hrp2 loads, else 30 boxes shaped
// like a humanoid), the exact nearest-surface-point query, and a scene edit (setPose).
//
// Every benchmark also reports `allocs` = heap allocations per query (global operator new
// is counted in this program), to document what FCL allocates per call.
//
// Medians: ./bench_scene --benchmark_repetitions=9 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <fcl/geometry/shape/box.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <new>
#include <optional>

#include "acyclic/core/rng.hpp"
#include "acyclic/core/se3.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "acyclic/robot/robot_description.hpp"
#include "acyclic/scene/robot_scene.hpp"
#include "acyclic/scene/scene_query.hpp"

#include "support/counting_new.hpp"

using namespace acyclic;

namespace {

constexpr int kCells = 224;  // 2 * 224^2 = 100352 triangles
constexpr double kExtent = 10.0;
constexpr int kPoses = 1024;

double terrainHeight(double x, double y) {
  return 0.15 * std::sin(0.9 * x) * std::cos(0.7 * y) + 0.05 * std::sin(3.1 * x + 1.3 * y);
}

TriangleMesh heightField() {
  Rng rng(42);
  TriangleMesh m;
  const double h = kExtent / kCells;
  for (int j = 0; j <= kCells; ++j)
    for (int i = 0; i <= kCells; ++i) {
      const double x = -kExtent / 2 + i * h, y = -kExtent / 2 + j * h;
      m.vertices.emplace_back(x, y, terrainHeight(x, y) + rng.uniform(-0.01, 0.01));
    }
  auto v = [](int i, int j) { return j * (kCells + 1) + i; };
  for (int j = 0; j < kCells; ++j)
    for (int i = 0; i < kCells; ++i) {
      m.triangles.emplace_back(v(i, j), v(i + 1, j), v(i + 1, j + 1));  // counter-clockwise seen from +z
      m.triangles.emplace_back(v(i, j), v(i + 1, j + 1), v(i, j + 1));
    }
  return m;
}

const Scene& terrain() {
  static const Scene scene = [] {
    Scene s;
    s.add(Obstacle("terrain", heightField()));
    return s;
  }();
  return scene;
}

// Poses over the inner 8 m x 8 m, centred around the local terrain height (+ offset), so a
// fraction of them touch the surface.
std::vector<Iso3> poses(double offsetLo, double offsetHi, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Iso3> out;
  for (int k = 0; k < kPoses; ++k) {
    const double x = rng.uniform(-4, 4), y = rng.uniform(-4, 4);
    const double yaw = rng.uniform(-M_PI, M_PI);
    out.push_back(makeIso(Vec3(x, y, terrainHeight(x, y) + rng.uniform(offsetLo, offsetHi)),
                          Quat(Eigen::AngleAxisd(yaw, Vec3::UnitZ()))));
  }
  return out;
}

struct AllocCounter {
  long long start = acyclic::test::heapAllocations();
  void report(benchmark::State& state) const {
    state.counters["allocs"] = benchmark::Counter(static_cast<double>(acyclic::test::heapAllocations() - start),
                                                  benchmark::Counter::kAvgIterations);
  }
};

void BM_BuildTerrainObstacle(benchmark::State& state) {
  const TriangleMesh mesh = heightField();
  for (auto _ : state) {
    Obstacle o("terrain", mesh);
    benchmark::DoNotOptimize(o.bvh().get());
  }
  state.counters["triangles"] = static_cast<double>(mesh.triangles.size());
}
BENCHMARK(BM_BuildTerrainObstacle)->Unit(benchmark::kMillisecond);

void BM_CollideBox(benchmark::State& state) {
  const Scene& s = terrain();
  std::vector<fcl::CollisionObjectd> boxes;
  for (const Iso3& X : poses(-0.05, 0.15, 1)) {
    boxes.emplace_back(std::make_shared<fcl::Boxd>(0.3, 0.2, 0.1), X);
    boxes.back().computeAABB();
  }
  SceneQueryData data;
  CollisionResult r;
  const CollisionRequest request;
  std::size_t k = 0, hits = 0, n = 0;
  for (int w = 0; w < 8; ++w) collide(s, boxes[w], request, r, data);  // warm the scratch
  const AllocCounter allocs;
  for (auto _ : state) {
    hits += collide(s, boxes[k], request, r, data) ? 1 : 0;
    k = (k + 1) % boxes.size();
    ++n;
  }
  allocs.report(state);
  state.counters["hit_rate"] = static_cast<double>(hits) / static_cast<double>(n);
}
BENCHMARK(BM_CollideBox)->Unit(benchmark::kMicrosecond);

void BM_DistanceBox(benchmark::State& state) {
  const Scene& s = terrain();
  std::vector<fcl::CollisionObjectd> boxes;
  for (const Iso3& X : poses(0.1, 0.3, 2)) {  // free boxes: the full distance search
    boxes.emplace_back(std::make_shared<fcl::Boxd>(0.3, 0.2, 0.1), X);
    boxes.back().computeAABB();
  }
  SceneQueryData data;
  DistanceResult r;
  const DistanceRequest request;
  std::size_t k = 0;
  for (int w = 0; w < 8; ++w) distance(s, boxes[w], request, r, data);
  const AllocCounter allocs;
  for (auto _ : state) {
    benchmark::DoNotOptimize(distance(s, boxes[k], request, r, data));
    k = (k + 1) % boxes.size();
  }
  allocs.report(state);
}
BENCHMARK(BM_DistanceBox)->Unit(benchmark::kMicrosecond);

// ---------------------------------------------------------------------------- robot

struct RobotFixture {
  std::optional<RobotDescription> robot;                    // HRP-2 when it loads
  std::vector<RobotCollisionData> placed;                   // one per pose (HRP-2)
  std::vector<std::vector<fcl::CollisionObjectd>> boxSets;  // fallback: 30 boxes per pose
};

// A 30-box stand-in for a humanoid (feet, shins, thighs, pelvis, torso, arms, head),
// soles at z = 0 of the pose frame.
std::vector<fcl::CollisionObjectd> humanoidBoxes(const Iso3& X) {
  std::vector<fcl::CollisionObjectd> out;
  auto add = [&](const Vec3& size, const Vec3& centre) {
    out.emplace_back(std::make_shared<fcl::Boxd>(size), X * makeIso(centre));
    out.back().computeAABB();
  };
  for (const double y : {-0.1, 0.1}) {
    add(Vec3(0.22, 0.12, 0.05), Vec3(0.02, y, 0.025));                                     // foot
    for (int k = 0; k < 3; ++k) add(Vec3(0.1, 0.1, 0.12), Vec3(0, y, 0.11 + 0.12 * k));    // shin
    for (int k = 0; k < 3; ++k) add(Vec3(0.12, 0.12, 0.12), Vec3(0, y, 0.47 + 0.12 * k));  // thigh
  }
  add(Vec3(0.25, 0.3, 0.1), Vec3(0, 0, 0.85));                                           // pelvis
  for (int k = 0; k < 3; ++k) add(Vec3(0.25, 0.32, 0.14), Vec3(0, 0, 0.97 + 0.14 * k));  // torso
  for (const double y : {-0.22, 0.22})
    for (int k = 0; k < 5; ++k) add(Vec3(0.08, 0.08, 0.1), Vec3(0, y, 1.3 - 0.1 * k));  // arm
  add(Vec3(0.18, 0.16, 0.2), Vec3(0, 0, 1.5));                                          // head
  return out;
}

const RobotFixture& robotFixture() {
  static const RobotFixture f = [] {
    RobotFixture built;
    const std::vector<Iso3> X = poses(-0.03, 0.1, 3);
    const std::string path = std::string(ACYCLIC_DATA_DIR) + "/robots/hrp2/hrp2.yaml";
    try {
      if (std::filesystem::exists(path)) built.robot.emplace(loadRobotDescription(path));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "bench_scene: HRP-2 not usable (%s), using 30 boxes\n", e.what());
      built.robot.reset();
    }
    if (built.robot) {
      const RobotModel& model = built.robot->model;
      RobotData kin(model);
      VecX q = built.robot->defaultConfiguration();
      const Iso3 X0 = rootPlacement(model, q);  // half-sitting: soles on z = 0
      for (const Iso3& Xk : X) {
        setRootPlacement(model, q, Xk * X0);
        forwardKinematics(model, kin, q);
        built.placed.emplace_back(built.robot->collision);
        built.placed.back().update(model, built.robot->collision, kin);
      }
    } else {
      for (const Iso3& Xk : X) built.boxSets.push_back(humanoidBoxes(Xk));
    }
    return built;
  }();
  return f;
}

void BM_CollideRobot(benchmark::State& state) {
  const Scene& s = terrain();
  const RobotFixture& f = robotFixture();
  SceneQueryData data;
  std::size_t k = 0, hits = 0, n = 0;
  if (f.robot) {
    state.SetLabel("HRP-2, " + std::to_string(f.robot->collision.ngeometries()) + " geometries");
    RobotSceneResult r;
    const RobotSceneRequest request;
    for (int w = 0; w < 8; ++w) collideRobot(s, f.robot->collision, f.placed[w], request, r, data);
    const AllocCounter allocs;
    for (auto _ : state) {
      hits += collideRobot(s, f.robot->collision, f.placed[k], request, r, data) ? 1 : 0;
      k = (k + 1) % f.placed.size();
      ++n;
    }
    allocs.report(state);
  } else {
    state.SetLabel("30 boxes (HRP-2 not available)");
    CollisionResult r;
    const CollisionRequest request;
    const std::vector<int> all;
    for (int w = 0; w < 8; ++w) collide(s, f.boxSets[w], all, request, r, data);
    const AllocCounter allocs;
    for (auto _ : state) {
      hits += collide(s, f.boxSets[k], all, request, r, data) ? 1 : 0;
      k = (k + 1) % f.boxSets.size();
      ++n;
    }
    allocs.report(state);
  }
  state.counters["hit_rate"] = static_cast<double>(hits) / static_cast<double>(n);
}
BENCHMARK(BM_CollideRobot)->Unit(benchmark::kMicrosecond);

// ---------------------------------------------------------------------------- nearest point

void BM_NearestSurfacePoint(benchmark::State& state) {
  const Scene& s = terrain();
  Rng rng(4);
  std::vector<Vec3> points;
  for (int k = 0; k < kPoses; ++k) {
    const double x = rng.uniform(-4, 4), y = rng.uniform(-4, 4);
    points.emplace_back(x, y, terrainHeight(x, y) + rng.uniform(0.0, 0.3));
  }
  NearestPointRequest request;
  request.maxDistance = static_cast<double>(state.range(0)) / 100.0;  // cm -> m; 0: unbounded
  if (state.range(0) == 0) request.maxDistance = std::numeric_limits<double>::infinity();
  SceneQueryData data;
  NearestPointResult r;
  for (int w = 0; w < 8; ++w) nearestSurfacePoint(s, points[w], request, r, data);
  std::size_t k = 0, found = 0, n = 0;
  const AllocCounter allocs;
  for (auto _ : state) {
    found += nearestSurfacePoint(s, points[k], request, r, data) ? 1 : 0;
    k = (k + 1) % points.size();
    ++n;
  }
  allocs.report(state);
  state.counters["found_rate"] = static_cast<double>(found) / static_cast<double>(n);
}
// Argument: search radius in cm (0 = unbounded); 5 cm is a typical contact epsilon.
BENCHMARK(BM_NearestSurfacePoint)->Arg(0)->Arg(5)->Unit(benchmark::kMicrosecond);

// ---------------------------------------------------------------------------- scene edit

void BM_SetPoseSmallObstacle(benchmark::State& state) {
  Scene s = terrain().clone();  // shares the terrain's BVH
  s.add(Obstacle::box("stair", Vec3(0.3, 1.0, 0.15)));
  Rng rng(5);
  const AllocCounter allocs;
  for (auto _ : state) s.setPose("stair", makeIso(Vec3(rng.uniform(-4, 4), rng.uniform(-4, 4), 0.1)));
  allocs.report(state);
}
BENCHMARK(BM_SetPoseSmallObstacle)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
