// Benchmarks of the guide planner (P1): planning time over 100 seeds on two scenes, HRP-2 on
// the paper's stairs and HyQ on a rubble field, reported as min / median / max counters
// (milliseconds), with the success count.
#include <benchmark/benchmark.h>

#include <algorithm>

#include "guide/guide_test_scenes.hpp"

using namespace acyclic;
using namespace acyclic::testing;

namespace {

void campaign(benchmark::State& state, const std::function<GuideResult(std::uint64_t)>& plan) {
  const int seeds = static_cast<int>(state.range(0));
  std::vector<double> ms;
  int solved = 0;
  double keys = 0, checks = 0;
  for (auto _ : state) {
    ms.clear();
    solved = 0;
    keys = checks = 0;
    for (int s = 1; s <= seeds; ++s) {
      const GuideResult r = plan(static_cast<std::uint64_t>(s));
      ms.push_back(1e3 * r.planningSeconds);
      solved += r.solved();
      keys += static_cast<double>(r.keyConfigurations.size());
      checks += static_cast<double>(r.validityChecks);
    }
  }
  std::sort(ms.begin(), ms.end());
  state.counters["min_ms"] = ms.front();
  state.counters["median_ms"] = ms[ms.size() / 2];
  state.counters["max_ms"] = ms.back();
  state.counters["solved"] = solved;
  state.counters["keys_avg"] = keys / seeds;
  state.counters["checks_avg"] = checks / seeds;
}

void BM_GuideHrp2Stairs(benchmark::State& state) {
  static const RobotVolumes r = shippedVolumes("hrp2");
  static const Scene scene = stairsScene();
  ReachabilityChecker checker(r.volumes, scene);
  campaign(state, [&](std::uint64_t seed) {
    GuidePlanner planner(reachabilityValidity(checker, hrp2Request()), hrp2StairsParameters(r.description, seed), 2);
    return planner.plan(hrp2Start(), hrp2Goal());
  });
}
BENCHMARK(BM_GuideHrp2Stairs)->Arg(100)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_GuideHyqRubble(benchmark::State& state) {
  static const RobotVolumes r = shippedVolumes("hyq");
  static const Scene scene = rubbleScene();
  ReachabilityChecker checker(r.volumes, scene);
  campaign(state, [&](std::uint64_t seed) {
    GuidePlanner planner(reachabilityValidity(checker, hyqRequest()), hyqRubbleParameters(seed));
    return planner.plan(hyqStart(), hyqGoal());
  });
}
BENCHMARK(BM_GuideHyqRubble)->Arg(100)->Iterations(1)->Unit(benchmark::kMillisecond);

// With OMPL's path simplification (off by default).
void BM_GuideHrp2StairsSimplified(benchmark::State& state) {
  static const RobotVolumes r = shippedVolumes("hrp2");
  static const Scene scene = stairsScene();
  ReachabilityChecker checker(r.volumes, scene);
  campaign(state, [&](std::uint64_t seed) {
    GuideParameters p = hrp2StairsParameters(r.description, seed);
    p.simplify = true;
    GuidePlanner planner(reachabilityValidity(checker, hrp2Request()), p, 2);
    GuideResult g = planner.plan(hrp2Start(), hrp2Goal());
    g.planningSeconds += g.simplifySeconds;
    return g;
  });
}
BENCHMARK(BM_GuideHrp2StairsSimplified)->Arg(100)->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

namespace {
// Validation resolution (x1000) and RRTConnect range (x1000, 0: OMPL's default) against the
// planning time, HRP-2 on the stairs (docs/reachability.md discusses the choice).
void BM_GuideHrp2StairsTuning(benchmark::State& state) {
  static const RobotVolumes r = shippedVolumes("hrp2");
  static const Scene scene = stairsScene();
  ReachabilityChecker checker(r.volumes, scene);
  campaign(state, [&](std::uint64_t seed) {
    GuideParameters p = hrp2StairsParameters(r.description, seed);
    p.validationResolution = 1e-3 * static_cast<double>(state.range(1));
    p.range = 1e-3 * static_cast<double>(state.range(2));
    GuidePlanner planner(reachabilityValidity(checker, hrp2Request()), p, 2);
    return planner.plan(hrp2Start(), hrp2Goal());
  });
}
BENCHMARK(BM_GuideHrp2StairsTuning)
    ->ArgsProduct({{30}, {10, 20, 30, 50}, {0, 200, 500}})
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
}  // namespace
