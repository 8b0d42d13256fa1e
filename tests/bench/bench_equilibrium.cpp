// Robustness query time (LP (10)/(11), one StaticEquilibrium per stance, set up beforehand)
// per backend and contact group, on the shared reference cases (skipped when absent) and on
// seeded random stances. Besides Google Benchmark's mean, every call is timed on its own and
// the per-call median / p90 (the statistics of the peer's table in shared/equilibrium/
// README.md) are reported as counters p50_us / p90_us.
// Measure like the peer: MALLOC_TRIM_THRESHOLD_=1000000000 MALLOC_TOP_PAD_=67108864
// MALLOC_MMAP_THRESHOLD_=1000000000 bench_equilibrium --benchmark_repetitions=10
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>

#include "equilibrium/equilibrium_cases.hpp"

using namespace acyclic;
using acyclic::testing::EqCase;

namespace {

struct Pool {
  std::vector<std::unique_ptr<StaticEquilibrium>> eq;
  std::vector<EquilibriumRequest> req;
  std::vector<ContactSet> contacts;
};

const std::map<std::string, std::string> kSharedGroup = {
    {"point2", "quad2"}, {"point3", "quad3"}, {"point4", "quad4"}, {"hum_feet", "hum_feet"}, {"hum_hand", "hum_hand"}};

const std::vector<EqCase>& sharedCases() {
  static const std::vector<EqCase> cases = [] {
    const std::string path = acyclic::testing::sharedCasesPath();
    return path.empty() ? std::vector<EqCase>{} : acyclic::testing::loadSharedCases(path);
  }();
  return cases;
}

Pool makePool(const std::string& group, bool shared, EquilibriumBackend backend) {
  Pool pool;
  std::vector<EqCase> cases;
  if (shared) {
    for (const auto& c : sharedCases())
      if (c.group == kSharedGroup.at(group)) cases.push_back(c);
  } else {
    Rng rng(12345);
    for (int i = 0; i < 500; ++i) cases.push_back(acyclic::testing::randomCase(rng, group));
  }
  for (const auto& c : cases) {
    pool.contacts.push_back(c.contacts());
    pool.eq.push_back(std::make_unique<StaticEquilibrium>(pool.contacts.back()));
    pool.req.push_back(c.request(backend));
  }
  return pool;
}

void reportPercentiles(benchmark::State& state, std::vector<double>& t, std::size_t n) {
  if (n == 0) return;
  std::sort(t.begin(), t.begin() + n);
  state.counters["p50_us"] = t[n / 2] * 1e6;
  state.counters["p90_us"] = t[(n * 9) / 10] * 1e6;
}

void BM_Robustness(benchmark::State& state, std::string group, bool shared, EquilibriumBackend backend) {
  if (shared && sharedCases().empty()) {
    state.SkipWithError("equilibrium/cases.json not found (set ACYCLIC_EXTERNAL_DATA, docs/testing.md)");
    return;
  }
  Pool pool = makePool(group, shared, backend);
  EquilibriumResult result;
  std::vector<double> times(1 << 18);
  std::size_t n = 0, i = 0;
  int inEquilibrium = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    pool.eq[i]->solve(pool.req[i], result);
    const auto t1 = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(result.b0);
    inEquilibrium += result.equilibrium;
    if (n < times.size()) times[n++] = std::chrono::duration<double>(t1 - t0).count();
    if (++i == pool.eq.size()) i = 0;
  }
  reportPercentiles(state, times, n);
  state.counters["generators"] = pool.eq.front()->numGenerators();
  state.counters["eq_fraction"] = static_cast<double>(inEquilibrium) / std::max<std::size_t>(1, state.iterations());
}

// Setting up a stance: generators, G about the centroid, rank of G (the peer: 0.4-2 us).
void BM_SetContacts(benchmark::State& state, std::string group) {
  Pool pool = makePool(group, false, EquilibriumBackend::Dense);
  StaticEquilibrium eq;
  std::size_t i = 0;
  for (auto _ : state) {
    eq.setContacts(pool.contacts[i]);
    benchmark::DoNotOptimize(eq.numGenerators());
    if (++i == pool.contacts.size()) i = 0;
  }
}

int registerAll() {
  for (const auto be : {EquilibriumBackend::Dense, EquilibriumBackend::Clp, EquilibriumBackend::ClpDual}) {
    for (const auto& group : acyclic::testing::randomGroups()) {
      for (const bool shared : {true, false}) {
        if (shared && !kSharedGroup.count(group)) continue;
        const std::string name =
            std::string("Robustness/") + toString(be) + "/" + (shared ? "shared/" : "random/") + group;
        benchmark::RegisterBenchmark(name.c_str(), BM_Robustness, group, shared, be)->Unit(benchmark::kMicrosecond);
      }
    }
  }
  for (const auto& group : acyclic::testing::randomGroups())
    benchmark::RegisterBenchmark(("SetContacts/" + group).c_str(), BM_SetContacts, group)
        ->Unit(benchmark::kMicrosecond);
  return 0;
}
const int registered = registerAll();

}  // namespace

BENCHMARK_MAIN();
