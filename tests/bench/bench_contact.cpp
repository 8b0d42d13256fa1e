// Benchmarks of the contact module (issue 5): sample database build per limb (N = 10^4), one
// candidate retrieval, one IK projection, one full contact generation (HRP-2 foot on a stair,
// HyQ foot on rubble). Targets: retrieval <= 50 us, IK <= 50 us median, full successful
// generation <= 0.3 ms median. Run the binary directly for the quoted figures.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <vector>

#include "acyclic/contact/contact_generator.hpp"
#include "acyclic/robot/kinematics.hpp"
#include "contact/contact_test_utils.hpp"

using namespace acyclic;

namespace {

void BM_BuildDatabase(benchmark::State& state, const RobotDescription* d, const char* limb) {
  SampleDatabaseParameters p;
  p.samples = 10000;
  p.progress = false;
  std::size_t bytes = 0;
  for (auto _ : state) {
    LimbSampleDatabase db = LimbSampleDatabase::build(*d, d->limbIndex(limb), p);
    bytes = db.memoryBytes();
    benchmark::DoNotOptimize(db);
  }
  state.counters["bytes"] = static_cast<double>(bytes);
}

struct Hrp2Stair {
  const RobotDescription& d = test::hrp2();
  Scene scene = test::stairsScene();
  VecX q = test::hrp2OnStep();
  int limb = d.limbIndex("rleg");
  std::vector<LimbContact> stance{test::contactAt(d, d.limbIndex("lleg"), q)};
};

struct HyqRubble {
  const RobotDescription& d = test::hyq();
  Scene scene = test::rubbleScene(1);
  VecX q = test::hyqStanding();
  int limb = d.limbIndex("lf");
  std::vector<LimbContact> stance{test::contactAt(d, d.limbIndex("rf"), q), test::contactAt(d, d.limbIndex("lh"), q),
                                  test::contactAt(d, d.limbIndex("rh"), q)};
};

template <class Case>
Iso3 limbRoot(const Case& c) {
  LimbChain chain(c.d.model, c.d.limbs[static_cast<std::size_t>(c.limb)]);
  RobotData data(c.d.model);
  forwardKinematics(c.d.model, data, c.q);
  chain.setBase(data.X_WJ[static_cast<std::size_t>(chain.parentJoint())]);
  return chain.X_WL();
}

template <class Case>
void BM_Retrieval(benchmark::State& state) {
  const Case c;
  const LimbSampleDatabase& db = test::database(c.d, c.d.limbs[static_cast<std::size_t>(c.limb)].name);
  const Iso3 X_WL = limbRoot(c);
  CandidateRequest req;
  req.epsilon = 1e-3 * static_cast<double>(state.range(0));
  CandidateResult r;
  CandidateQueryData data;
  for (auto _ : state) {
    findCandidates(db, c.scene, X_WL, req, r, data);
    benchmark::DoNotOptimize(r.candidates.data());
  }
  state.counters["candidates"] = static_cast<double>(r.candidates.size());
  state.counters["samples_tested"] = r.samplesTested;
  state.counters["nodes"] = r.nodesVisited;
  state.counters["tests"] = r.triangleTests;
  state.counters["exact_tests"] = r.exactTests;
  state.counters["triangles"] = r.trianglesConsidered;
}

// One projection of a retrieved candidate (the candidates in turn), warm-started from its sample.
template <class Case>
void BM_IkProjection(benchmark::State& state) {
  const Case c;
  const Limb& limb = c.d.limbs[static_cast<std::size_t>(c.limb)];
  const LimbSampleDatabase& db = test::database(c.d, limb.name);
  LimbChain chain(c.d.model, limb);
  RobotData data(c.d.model);
  forwardKinematics(c.d.model, data, c.q);
  chain.setBase(data.X_WJ[static_cast<std::size_t>(chain.parentJoint())]);
  CandidateResult r;
  CandidateQueryData qd;
  findCandidates(db, c.scene, chain.X_WL(), CandidateRequest(), r, qd);
  std::vector<std::pair<IkTarget, int>> targets;
  for (const Candidate& cand : resolveCandidates(db, chain.X_WL(), r, qd)) {
    LimbVector ql;
    db.joints(cand.sample, ql);
    chain.update(ql);
    if (limb.contactType == ContactType::Surface && chain.X_WC().linear().col(2).dot(cand.normal) < std::cos(0.8))
      continue;  // the generator does not project these
    IkTarget t;
    t.position = cand.point;
    if (limb.contactType == ContactType::Surface) {
      t.kind = IkTarget::Kind::Pose;
      t.rotation = alignContactRotation(chain.X_WC().linear(), cand.normal);
    }
    targets.emplace_back(t, cand.sample);
  }
  std::size_t k = 0;
  long converged = 0, total = 0;
  IkResult res;
  LimbVector q;
  const IkParameters p;
  std::vector<double> us;
  us.reserve(1 << 20);
  for (auto _ : state) {
    const auto& t = targets[k];
    k = (k + 1) % targets.size();
    db.joints(t.second, q);
    const auto t0 = std::chrono::steady_clock::now();
    converged += solveIk(chain, t.first, p, q, res) ? 1 : 0;
    if (us.size() < us.capacity())
      us.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count());
    ++total;
  }
  state.counters["converged"] = static_cast<double>(converged) / static_cast<double>(total);
  // Median over the candidates' projections (each call timed; the mean above mixes quick
  // convergences with stalled failures).
  std::nth_element(us.begin(), us.begin() + static_cast<std::ptrdiff_t>(us.size() / 2), us.end());
  state.counters["median_us"] = us.empty() ? 0.0 : us[us.size() / 2];
}

template <class Case>
void BM_GenerateContact(benchmark::State& state) {
  const Case c;
  ContactGenerator gen(c.d, c.scene, test::databases(c.d));
  const ContactRequest req = test::placeLimb(c.q, c.limb, c.stance);
  ContactResult r;
  for (auto _ : state) {
    gen.generate(req, r);
    if (r.status != ContactStatus::Success) state.SkipWithError("contact generation failed");
  }
  state.counters["tried"] = r.tried;
  state.counters["candidates"] = r.candidates;
}

void BM_MaintainContact(benchmark::State& state) {
  const Hrp2Stair c;
  ContactGenerator gen(c.d, c.scene, test::databases(c.d));
  const ContactRequest req = test::placeLimb(c.q, c.limb, c.stance);
  ContactResult r;
  gen.generate(req, r);
  const LimbContact kept = r.contact;
  VecX q2 = r.configuration;
  q2[0] += 0.03;
  MaintainRequest m;
  m.configuration = &q2;
  m.contact = &kept;
  m.contacts = &c.stance;
  for (auto _ : state) {
    gen.maintain(m, r);
    if (r.status != ContactStatus::Success) state.SkipWithError("maintain failed");
  }
}

}  // namespace

BENCHMARK_CAPTURE(BM_BuildDatabase, hrp2_rleg, &test::hrp2(), "rleg")->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_BuildDatabase, hrp2_rarm, &test::hrp2(), "rarm")->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_CAPTURE(BM_BuildDatabase, hyq_lf, &test::hyq(), "lf")->Unit(benchmark::kMillisecond)->Iterations(1);
// Argument: epsilon in mm (30 = the default of ContactGeneratorParameters).
BENCHMARK_TEMPLATE(BM_Retrieval, Hrp2Stair)->Arg(30)->Arg(20)->Arg(10)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_Retrieval, HyqRubble)->Arg(30)->Arg(20)->Arg(10)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_IkProjection, Hrp2Stair)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_IkProjection, HyqRubble)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_GenerateContact, Hrp2Stair)->Unit(benchmark::kMicrosecond);
BENCHMARK_TEMPLATE(BM_GenerateContact, HyqRubble)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MaintainContact)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
