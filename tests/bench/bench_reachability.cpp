// Benchmarks of the reachability module: one reachability check (eq. 5) for HRP-2 on the
// stairs and HyQ on a rubble field, and the ROM build time per limb (paper Appendix A).
// Per-call medians are measured call by call and reported as counters (median_us, p90_us).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>

#include "guide/guide_test_scenes.hpp"  // scenes and requests only (no guide symbol is linked)

using namespace acyclic;
using namespace acyclic::testing;

namespace {

// Root configurations drawn as the guide planner draws them (uniform in the bounds, upright).
std::vector<RootConfiguration> samples(const GuideParameters& p, int extra, int n) {
  Rng rng(123);
  std::vector<RootConfiguration> out;
  for (int i = 0; i < n; ++i) {
    Vec3 pos, rpy;
    for (int k = 0; k < 3; ++k) {
      pos[k] = rng.uniform(p.positionBounds.min()[k], p.positionBounds.max()[k]);
      rpy[k] = rng.uniform(p.rpyLower[k], p.rpyUpper[k]);
    }
    RootConfiguration q(pos, Quat(rotationFromRpy(rpy)));
    q.extraJoints = ExtraRootJoints::Zero(extra);
    out.push_back(q);
  }
  return out;
}

void runChecks(benchmark::State& state, ReachabilityChecker& checker, const ReachabilityRequest& request,
               const std::vector<RootConfiguration>& qs) {
  ReachabilityResult res;
  std::size_t i = 0;
  long valid = 0;
  for (auto _ : state) {
    valid += checker.check(qs[i], request, res);
    if (++i == qs.size()) i = 0;
  }
  // Per-call distribution over the sample set.
  std::vector<double> us;
  us.reserve(qs.size());
  valid = 0;
  for (const auto& q : qs) {
    const auto t0 = std::chrono::steady_clock::now();
    valid += checker.check(q, request, res);
    us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(us.begin(), us.end());
  state.counters["median_us"] = us[us.size() / 2];
  state.counters["p90_us"] = us[us.size() * 9 / 10];
  state.counters["max_us"] = us.back();
  state.counters["valid_pct"] = 100.0 * static_cast<double>(valid) / static_cast<double>(qs.size());
}

void BM_CheckHrp2Stairs(benchmark::State& state) {
  static const RobotVolumes r = shippedVolumes("hrp2");
  static const Scene scene = stairsScene();
  ReachabilityChecker checker(r.volumes, scene);
  runChecks(state, checker, hrp2Request(), samples(hrp2StairsParameters(r.description, 0), 2, 5000));
}
BENCHMARK(BM_CheckHrp2Stairs);

void BM_CheckHyqRubble(benchmark::State& state) {
  static const RobotVolumes r = shippedVolumes("hyq");
  static const Scene scene = rubbleScene();
  ReachabilityChecker checker(r.volumes, scene);
  runChecks(state, checker, hyqRequest(), samples(hyqRubbleParameters(0), 0, 5000));
}
BENCHMARK(BM_CheckHyqRubble);

// Valid configurations only (as the states of a guide path): every required limb is tested,
// the most expensive kind of check.
void BM_CheckHrp2StairsValidStates(benchmark::State& state) {
  static const RobotVolumes r = shippedVolumes("hrp2");
  static const Scene scene = stairsScene();
  ReachabilityChecker checker(r.volumes, scene);
  ReachabilityResult res;
  std::vector<RootConfiguration> valid;
  for (const auto& q : samples(hrp2StairsParameters(r.description, 0), 2, 50000)) {
    if (checker.check(q, hrp2Request(), res)) valid.push_back(q);
  }
  runChecks(state, checker, hrp2Request(), valid);
}
BENCHMARK(BM_CheckHrp2StairsValidStates);

// ROM of one limb from the URDF: 100000 collision-free samples, hull, 38 faces.
void BM_RomBuild(benchmark::State& state, const std::string& robot, int limb) {
  static const RobotDescription hrp2 = loadRobotDescription(std::string(ACYCLIC_DATA_DIR) + "/robots/hrp2/hrp2.yaml");
  static const RobotDescription hyq = loadRobotDescription(std::string(ACYCLIC_DATA_DIR) + "/robots/hyq/hyq.yaml");
  const RobotDescription& d = robot == "hrp2" ? hrp2 : hyq;
  RomParameters p;
  RomBuildResult r;
  for (auto _ : state) r = buildRom(d, limb, p);
  state.counters["attempts"] = static_cast<double>(r.attempts);
  state.counters["hull_faces"] = r.hull.faceCount();
  state.counters["rom_volume_pct"] = 100.0 * r.rom.volume() / r.hull.volume();
}
BENCHMARK_CAPTURE(BM_RomBuild, hrp2_rleg, std::string("hrp2"), 0)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RomBuild, hrp2_rarm, std::string("hrp2"), 2)->Iterations(1)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RomBuild, hyq_lf, std::string("hyq"), 0)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
