// End-to-end tests of the P1 -> P2 pipeline (planner/planner.hpp): problems built in code (the
// planner module does not link the io module), every plan re-checked by verifyPlan.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <type_traits>

#include "acyclic/contact/limb_sample_database.hpp"
#include "acyclic/core/error.hpp"
#include "acyclic/core/files.hpp"
#include "acyclic/core/se3.hpp"
#include "acyclic/planner/planner.hpp"
#include "acyclic/planner/planner_setup.hpp"
#include "acyclic/planner/verify.hpp"
#include "acyclic/reachability/rom_builder.hpp"
#include "acyclic/robot/robot_description.hpp"
#include "acyclic/scene/scene.hpp"
#include "acyclic/scene/scene_io.hpp"
#include "planner/report_dump.hpp"
#include "planner/scenario_problems.hpp"

using namespace acyclic;

namespace {

using acyclic::test::dump;

Problem hyqFlat(double distance, std::uint64_t seed) { return test::hyqFlatProblem(distance, seed); }

// data/problems/hrp2_stairs.yaml, built in code (scenario_problems.hpp).
Problem hrp2Stairs(std::uint64_t seed) { return test::stairsProblem(seed); }

}  // namespace

TEST(Planner, StatusNames) {
  EXPECT_STREQ(toString(PlanStatus::Solved), "solved");
  EXPECT_STREQ(toString(PlanStatus::ContactPlanningFailed), "contact_planning_failed");
  EXPECT_STREQ(toString(PlanStatus::InvalidGoal), "invalid_goal");
  EXPECT_EQ(guideSeed(7, 0), 7u);
  EXPECT_NE(guideSeed(7, 1), guideSeed(7, 2));
}

// A problem built in code gets the loader's checks (validate), as an InputError naming the
// field, before anything is planned; a default Problem's orientation bounds are set.
TEST(Planner, ProblemsBuiltInCodeAreValidated) {
  EXPECT_NO_THROW(validate(hyqFlat(0.8, 0)));
  const Problem fresh;
  EXPECT_TRUE(fresh.rpyLower.allFinite() && fresh.rpyUpper.allFinite());
  EXPECT_TRUE((fresh.rpyLower.array() < fresh.rpyUpper.array()).all());
  auto error = [](const Problem& p) {
    try {
      Planner().solve(p);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("<no error>");
  };
  EXPECT_EQ(error(fresh), "robot: the problem has no robot");
  Problem p = hyqFlat(0.8, 0);
  p.limbs.clear();
  EXPECT_EQ(error(p),
            "limbs: the problem plans no limb (list indices of the robot's 4 limbs; a problem file's "
            "default is all of them)");
  p = hyqFlat(0.8, 0);
  p.limbs.push_back(0);
  EXPECT_EQ(error(p), "limbs: limb 'lf' listed twice");
  p = hyqFlat(0.8, 0);
  p.limbs.push_back(7);
  EXPECT_EQ(error(p), "limbs: no limb 7 (the robot has 4)");
  p = hyqFlat(0.8, 0);
  p.heuristics.pop_back();
  EXPECT_EQ(error(p), "heuristics: expected one entry per robot limb (4), got 3");
  // Heuristic names are the contact layer's (contact/heuristic.hpp): a problem's choice, or the
  // description's default when the problem leaves it empty.
  p = hyqFlat(0.8, 0);
  p.heuristics[1] = "fastest";
  EXPECT_EQ(error(p), "heuristics: unknown heuristic 'fastest', expected one of: manipulability, efort, reference");
  p = hyqFlat(0.8, 0);
  p.heuristics[1] = "";
  auto robot = std::make_shared<RobotDescription>(*p.robot);
  robot->limbs[1].heuristic = "fastest";
  p.robot = robot;
  EXPECT_EQ(error(p), robot->file +
                          ": limbs[1].heuristic: unknown heuristic 'fastest', expected one of: "
                          "manipulability, efort, reference");
  p = hyqFlat(0.8, 0);
  p.goal.position.x() = NAN;
  EXPECT_EQ(error(p), "goal: the root configuration is not finite");
  p = hyqFlat(0.8, 0);
  p.start.position.z() = 2.0;
  EXPECT_EQ(error(p), "start: root position (0, 0, 2) is outside the bounds (-0.5, -0.5, 0.45) .. (1.3, 0.5, 0.7)");
  p = hyqFlat(0.8, 0);
  p.positionBounds.setEmpty();
  EXPECT_EQ(error(p).rfind("bounds.position: expected finite bounds with min <= max", 0), 0u) << error(p);
  p = hyqFlat(0.8, 0);
  p.parameters.threads = 0;
  EXPECT_EQ(error(p), "parameters.threads: expected a number >= 1, got 0");
  p = hyqFlat(0.8, 0);
  p.parameters.scale = 0.5;
  EXPECT_EQ(error(p), "parameters.scale: expected a number in [1, 10], got 0.5");
  // The set-up owns what it points to: it moves, it does not copy.
  static_assert(!std::is_copy_constructible_v<PlannerSetup> && std::is_move_constructible_v<PlannerSetup>);
}

TEST(Planner, HyqWalksOnFlatGround) {
  for (std::uint64_t seed : {0, 1, 2, 3, 4}) {
    const Problem problem = hyqFlat(0.8, seed);
    const PlanResult r = Planner().solve(problem);
    ASSERT_TRUE(r.solved()) << "seed " << seed << ": " << r.message;
    EXPECT_EQ(r.plan.status, PlanStatus::Solved);
    EXPECT_GE(r.plan.states.size(), r.plan.keyConfigurations.size());
    const VerifyReport v = verifyPlan(problem, r.plan);
    EXPECT_TRUE(v.ok()) << "seed " << seed << ":\n" << dump(v);
    EXPECT_NEAR(r.plan.states.back().root.position.x(), 0.8, 1e-9);
  }
}

TEST(Planner, Hrp2ClimbsTheStairs) {
  for (std::uint64_t seed : {0, 1, 2}) {
    const Problem problem = hrp2Stairs(seed);
    const PlanResult r = Planner().solve(problem);
    ASSERT_TRUE(r.solved()) << "seed " << seed << ": " << r.message;
    const VerifyReport v = verifyPlan(problem, r.plan);
    EXPECT_TRUE(v.ok()) << "seed " << seed << ":\n" << dump(v);
  }
}

namespace {
void expectSamePlan(const Plan& a, const Plan& b) {
  ASSERT_EQ(a.states.size(), b.states.size());
  EXPECT_EQ(a.status, b.status);
  ASSERT_EQ(a.guide.size(), b.guide.size());
  for (std::size_t i = 0; i < a.guide.size(); ++i)
    EXPECT_EQ(a.guide.waypoints[i].position, b.guide.waypoints[i].position) << "waypoint " << i;
  for (std::size_t i = 0; i < a.states.size(); ++i) {
    const PlanState &s = a.states[i], &t = b.states[i];
    EXPECT_EQ(s.q, t.q) << "state " << i;
    EXPECT_EQ(s.b0, t.b0) << "state " << i;
    EXPECT_EQ(s.broke, t.broke) << "state " << i;
    EXPECT_EQ(s.made, t.made) << "state " << i;
    ASSERT_EQ(s.contacts.size(), t.contacts.size()) << "state " << i;
    for (std::size_t c = 0; c < s.contacts.size(); ++c) {
      EXPECT_EQ(s.contacts[c].limb, t.contacts[c].limb);
      EXPECT_EQ(s.contacts[c].placement.matrix(), t.contacts[c].placement.matrix());
    }
  }
  EXPECT_EQ(a.counters, b.counters);
}
}  // namespace

TEST(Planner, SameSeedSamePlan) {
  const Problem problem = hrp2Stairs(3);
  const PlanResult a = Planner().solve(problem), b = Planner().solve(problem);
  EXPECT_EQ(a.status, b.status);
  expectSamePlan(a.plan, b.plan);
  // Another seed, another guide.
  const PlanResult c = Planner().solve(hrp2Stairs(4));
  ASSERT_GE(a.plan.guide.size(), 2u);
  ASSERT_GE(c.plan.guide.size(), 2u);
  EXPECT_NE(c.plan.guide.waypoints[1].position, a.plan.guide.waypoints[1].position);
}

TEST(Planner, StatusesOfBadStartsAndGoals) {
  Problem p = hyqFlat(0.8, 0);
  p.goal.position.z() = 1.4;  // within the bounds, but no leg reaches the floor from there
  p.positionBounds.max().z() = 1.5;
  PlanResult r = Planner().solve(p);
  EXPECT_EQ(r.status, PlanStatus::InvalidGoal);
  EXPECT_EQ(r.plan.status, PlanStatus::InvalidGoal);
  EXPECT_NE(r.message.find("invalid goal"), std::string::npos) << r.message;

  p = hyqFlat(0.8, 0);
  p.start.position.z() = 1.4;
  p.positionBounds.max().z() = 1.5;
  r = Planner().solve(p);
  EXPECT_EQ(r.status, PlanStatus::InvalidStart);
  EXPECT_NE(r.message.find("invalid start"), std::string::npos) << r.message;
}

TEST(Planner, ReportsWhereContactPlanningFailed) {
  Problem p = hyqFlat(0.8, 0);
  p.parameters.robustness = 1e6;  // no state holds a million newtons of margin
  p.parameters.maxReplans = 1;
  const PlanResult r = Planner().solve(p);
  EXPECT_EQ(r.status, PlanStatus::InvalidStart);
  EXPECT_NE(r.message.find("not in robust static equilibrium"), std::string::npos) << r.message;

  p = hyqFlat(0.8, 0);
  p.parameters.maxTries = 0;
  p.parameters.step = 2.0;  // one key configuration at the goal, 0.8 m away: no foot can stay
  p.parameters.maxReplans = 2;
  const PlanResult f = Planner().solve(p);
  EXPECT_EQ(f.status, PlanStatus::ContactPlanningFailed);
  EXPECT_EQ(f.diagnostics.guides, 3);
  EXPECT_EQ(f.diagnostics.keyConfiguration, 1);
  EXPECT_NE(f.message.find("contact planning failed at key configuration 1 of guide 3"), std::string::npos)
      << f.message;
  EXPECT_EQ(f.plan.counters.at("guides"), 3);
  EXPECT_GT(f.diagnostics.outcomes.total(), 0);
}

TEST(Planner, ParallelAttemptsGiveTheSerialPlan) {
  // Seed 2 of the stairs needs several guides (replanning); with 3 threads the attempts of a
  // round run at once, and the first success in attempt order is kept, as serially.
  for (std::uint64_t seed : {1, 2}) {
    Problem serial = hrp2Stairs(seed);
    const PlanResult a = Planner().solve(serial);
    Problem parallel = serial;
    parallel.parameters.threads = 3;
    const PlanResult b = Planner().solve(parallel), c = Planner().solve(parallel);
    ASSERT_TRUE(a.solved()) << a.message;
    EXPECT_EQ(b.status, a.status);
    expectSamePlan(a.plan, b.plan);
    expectSamePlan(b.plan, c.plan);
    EXPECT_EQ(b.diagnostics.guides, a.diagnostics.guides);
    const VerifyReport v = verifyPlan(parallel, b.plan);
    EXPECT_TRUE(v.ok()) << dump(v);
  }
}

namespace {
struct CliRun {
  int code;
  std::string out;
};
// Runs the acyclic CLI in `dir` (the CLI binary is built with the tests, as tests/app's).
CliRun cli(const std::filesystem::path& dir, const std::string& args) {
  const std::string cmd = "cd '" + dir.string() + "' && " + std::string(ACYCLIC_CLI_PATH) + " " + args + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  std::string out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p.get())) out += buf.data();
  const int status = pclose(p.release());
  return {WEXITSTATUS(status), out};
}
std::string withoutTimings(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  return text.substr(0, text.find("\"timings\""));
}
}  // namespace

TEST(PlanCli, DefaultProblemOutputPolicyAndByteStablePlans) {
  const auto dir = std::filesystem::temp_directory_path() / "acyclic_test_plan_cli";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  // No problem: the shipped HRP-2 stairs, written to hrp2_stairs.plan.json.
  CliRun r = cli(dir, "plan");
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("hrp2_stairs: solved (seed 0)"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("plan written to hrp2_stairs.plan.json"), std::string::npos) << r.out;
  const std::string stairs = std::string(ACYCLIC_DATA_DIR) + "/problems/hrp2_stairs.yaml";
  r = cli(dir, "verify " + stairs + " hrp2_stairs.plan.json");
  EXPECT_EQ(r.code, 0) << r.out;
  // The default output is never overwritten silently.
  r = cli(dir, "plan --seed 1");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("hrp2_stairs.plan.json: output: exists; pass --force"), std::string::npos) << r.out;
  r = cli(dir, "plan --seed 1 --force");
  EXPECT_EQ(r.code, 0) << r.out;
  // Same seed, same file apart from the timings; also with parallel attempts.
  r = cli(dir, "plan " + stairs + " --seed 2 -o a.json");
  ASSERT_EQ(r.code, 0) << r.out;
  r = cli(dir, "plan " + stairs + " --seed 2 -o b.json --threads 2");
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string a = withoutTimings(dir / "a.json");
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, withoutTimings(dir / "b.json"));
  // Bad input.
  r = cli(dir, "plan missing.yaml");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("missing.yaml"), std::string::npos) << r.out;
  // Not solved: exit 1 with the diagnostics.
  r = cli(dir, "plan " + stairs + " --time-limit 0.000001 -o c.json");
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("time_limit"), std::string::npos) << r.out;
  std::filesystem::remove_all(dir);
}

TEST(PlannerSetup, SameForAnyNumberOfSetupThreads) {
  // Limbs are built in parallel; each from its own seeded stream, so the set-up (volumes and
  // databases) is the same for 1 and 2 threads.
  Problem problem = hyqFlat(0.8, 0);
  problem.parameters.samples = 800;
  std::vector<std::shared_ptr<const PlannerSetup>> setups;
  for (int threads : {1, 2}) {
    const std::string dir = ::testing::TempDir() + "/acyclic_setup_threads_" + std::to_string(threads);
    std::filesystem::remove_all(dir);
    PlannerOptions o;
    o.setupThreads = threads;
    o.romCacheDir = dir + "/roms";
    o.sampleCacheDir = dir + "/samples";
    o.rom.samples = 6000;
    setups.push_back(Planner(o).prepare(problem));
    std::filesystem::remove_all(dir);
  }
  for (std::size_t k = 0; k < problem.robot->limbs.size(); ++k) {
    const ConvexPolytope& a = setups[0]->volumes.limbs()[k].rom;
    const ConvexPolytope& b = setups[1]->volumes.limbs()[k].rom;
    ASSERT_EQ(a.mesh.vertices.size(), b.mesh.vertices.size());
    for (std::size_t i = 0; i < a.mesh.vertices.size(); ++i) EXPECT_EQ(a.mesh.vertices[i], b.mesh.vertices[i]);
    EXPECT_TRUE(*setups[0]->databases[k] == *setups[1]->databases[k]);
  }
}

TEST(PlannerSetup, TimeLimitHoldsDuringSetUp) {
  // A cold cache and a time limit shorter than the set-up: time_limit, no plan, nothing cached.
  Problem problem = hyqFlat(0.8, 0);
  problem.parameters.timeLimit = 0.05;
  const std::string dir = ::testing::TempDir() + "/acyclic_setup_time_limit";
  std::filesystem::remove_all(dir);
  PlannerOptions o;
  o.romCacheDir = dir + "/roms";
  o.sampleCacheDir = dir + "/samples";
  o.rom.convergence = 0;  // 100000 uniform samples per limb: far longer than 0.05 s
  o.start = std::chrono::steady_clock::now();
  const PlanResult r = Planner(o).solve(problem);
  EXPECT_EQ(r.status, PlanStatus::TimeLimit);
  EXPECT_NE(r.message.find("during set-up"), std::string::npos) << r.message;
  EXPECT_TRUE(r.plan.states.empty());
  EXPECT_EQ(r.plan.status, PlanStatus::TimeLimit);
  EXPECT_TRUE(r.plan.timings.count("load"));
  EXPECT_GE(r.plan.timings.at("total"), r.plan.timings.at("setup"));
  // Whatever is in the cache is complete (a job that finished before the limit): no temporary
  // file, and every data file loads.
  for (const char* sub : {"/roms", "/samples"}) {
    std::error_code ec;
    if (!std::filesystem::exists(dir + sub, ec)) continue;
    for (const auto& e : std::filesystem::directory_iterator(dir + sub)) {
      const std::string name = e.path().filename().string();
      EXPECT_EQ(name.find(".tmp"), std::string::npos) << name;
      if (e.path().extension() == ".obj") {
        EXPECT_NO_THROW(loadRomMesh(e.path().string())) << name;
      }
      if (e.path().extension() == ".samples") {
        EXPECT_NO_THROW(LimbSampleDatabase::deserialize(readFile(e.path().string()), 0, name)) << name;
      }
    }
  }
  std::filesystem::remove_all(dir);
}

TEST(PlannerEmbedding, ProgressReportsEveryPhaseInOrderAndChangesNothing) {
  const Problem problem = hrp2Stairs(1);
  std::vector<PlanProgress> seen;
  PlannerOptions o;
  o.onProgress = [&seen](const PlanProgress& p) { seen.push_back(p); };
  const PlanResult with = Planner(o).solve(problem);
  const PlanResult without = Planner().solve(problem);
  ASSERT_TRUE(with.solved()) << with.message;
  expectSamePlan(with.plan, without.plan);
  ASSERT_GE(seen.size(), 4u);
  EXPECT_EQ(seen.front().phase, PlanProgress::Phase::SetUp);
  EXPECT_EQ(seen.back().phase, PlanProgress::Phase::Done);
  EXPECT_EQ(seen.back().status, PlanStatus::Solved);
  int guides = 0, lastKey = 0, keys = 0;
  double lastSeconds = 0;
  for (const PlanProgress& p : seen) {
    EXPECT_GE(p.seconds, lastSeconds);
    lastSeconds = p.seconds;
    if (p.phase == PlanProgress::Phase::Guide) {
      ++guides;
      lastKey = 0;
    }
    if (p.phase == PlanProgress::Phase::Contacts) {
      EXPECT_EQ(p.attempt, guides - 1);
      EXPECT_GT(p.keyConfiguration, lastKey);  // each key once, in order, from 1
      EXPECT_LT(p.keyConfiguration, p.keyConfigurations);
      lastKey = p.keyConfiguration;
      keys = p.keyConfigurations;
    }
  }
  EXPECT_EQ(guides, with.diagnostics.guides);
  // The solved attempt reported every key configuration after the start.
  EXPECT_EQ(lastKey, keys - 1);
  EXPECT_EQ(static_cast<std::size_t>(keys), with.plan.keyConfigurations.size());
  EXPECT_STREQ(toString(PlanProgress::Phase::Contacts), "contacts");
}

TEST(PlannerEmbedding, StopEndsTheSolveWithTheStatusStopped) {
  const Problem problem = hrp2Stairs(1);
  // Fired from the start (warm cache: the set-up is loaded, not built): nothing planned.
  {
    PlannerOptions o;
    o.stop = TerminationCondition([]() { return true; });
    const PlanResult r = Planner(o).solve(problem);
    EXPECT_EQ(r.status, PlanStatus::Stopped);
    EXPECT_EQ(r.plan.status, PlanStatus::Stopped);
    EXPECT_TRUE(r.plan.states.empty());
    EXPECT_EQ(r.diagnostics.guides, 0) << r.message;
  }
  // Fired by the progress callback at the third key configuration: P2 stops there, the plan
  // keeps the states reached, and they are the first states of the full plan.
  const PlanResult full = Planner().solve(problem);
  ASSERT_TRUE(full.solved());
  std::atomic<bool> fire{false};
  PlannerOptions o;
  o.stop = TerminationCondition([&fire]() { return fire.load(); });
  o.onProgress = [&fire](const PlanProgress& p) {
    if (p.phase == PlanProgress::Phase::Contacts && p.keyConfiguration == 3) fire = true;
  };
  const PlanResult r = Planner(o).solve(problem);
  EXPECT_EQ(r.status, PlanStatus::Stopped) << r.message;
  EXPECT_EQ(r.plan.status, PlanStatus::Stopped);
  ASSERT_FALSE(r.plan.states.empty());
  ASSERT_LT(r.plan.states.size(), full.plan.states.size());
  for (std::size_t i = 0; i < r.plan.states.size(); ++i) EXPECT_EQ(r.plan.states[i].q, full.plan.states[i].q) << i;
}

TEST(PlannerEmbedding, StopDuringSetUpCachesNothing) {
  Problem problem = hyqFlat(0.8, 0);
  const std::string dir = ::testing::TempDir() + "/acyclic_setup_stop";
  std::filesystem::remove_all(dir);
  PlannerOptions o;
  o.romCacheDir = dir + "/roms";
  o.sampleCacheDir = dir + "/samples";
  o.rom.convergence = 0;  // 100000 uniform samples per limb: long enough to be stopped
  std::atomic<int> polls{0};
  o.stop = TerminationCondition([&polls]() { return ++polls > 200; });
  const PlanResult r = Planner(o).solve(problem);
  EXPECT_EQ(r.status, PlanStatus::Stopped);
  EXPECT_NE(r.message.find("during set-up"), std::string::npos) << r.message;
  EXPECT_TRUE(r.plan.states.empty());
  std::error_code ec;
  for (const char* sub : {"/roms", "/samples"}) {
    if (!std::filesystem::exists(dir + sub, ec)) continue;
    for (const auto& e : std::filesystem::directory_iterator(dir + sub)) {
      EXPECT_EQ(e.path().filename().string().find(".tmp"), std::string::npos) << e.path();
    }
  }
  std::filesystem::remove_all(dir);
}
