// The time limit as a user sees it: a problem whose goal cannot be reached
// (tests/data/planner/hyq_unreachable.yaml) makes `acyclic plan --time-limit T` exit 1 with
// the diagnostics of where it failed, and no plan file. How long past T the whole command
// takes is a wall-clock figure: it is measured by the `bench_resource_check` benchmark
// (scripts/resource-check.py, ctest -L bench), not asserted here.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "app/cli_runner.hpp"

namespace {

struct TimedRun {
  int code;
  std::string out;
  double seconds;
};

TimedRun timedPlan(const std::string& args) {
  const std::string cmd = std::string(ACYCLIC_CLI_PATH) + " plan " + args + " 2>&1";
  const auto t0 = std::chrono::steady_clock::now();
  const acyclic::test::ShellRun r = acyclic::test::runShell(cmd);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return {r.code, r.out, s};
}

}  // namespace

TEST(TimeLimit, UnreachableGoalStopsAtTheLimitWithDiagnostics) {
  const auto dir = std::filesystem::temp_directory_path() / "acyclic_test_time_limit";
  std::filesystem::create_directories(dir);
  const std::string problem = std::string(ACYCLIC_TEST_DATA_DIR) + "/planner/hyq_unreachable.yaml";
  const std::string out = (dir / "unreachable.json").string();
  // Set-up first (ROM and sample caches on first use; not interruptible, see docs/reliability.md).
  TimedRun r = timedPlan(problem + " --time-limit 0.000001 -o " + out);
  ASSERT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("time_limit"), std::string::npos) << r.out;

  for (double limit : {5.0}) {
    SCOPED_TRACE(limit);
    r = timedPlan(problem + " --time-limit " + std::to_string(limit) + " -o " + out);
    EXPECT_EQ(r.code, 1) << r.out;
    std::printf("time limit %.1f s: exit %d after %.3f s of wall-clock time (informative)\n", limit, r.code, r.seconds);
    // Where it failed: the guide (P1) found no path, after how long and how much search.
    EXPECT_NE(r.out.find("hyq_unreachable: time_limit"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("guide: no guide path found within"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("states explored; closest root to the goal reached from the start"), std::string::npos)
        << r.out;
    EXPECT_FALSE(std::filesystem::exists(out)) << "no state planned: no plan file";
  }
  std::filesystem::remove_all(dir);
}
