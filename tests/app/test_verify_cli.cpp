// `acyclic verify` as a user runs it: exit codes and printed violations.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "acyclic/io/plan_io.hpp"
#include "acyclic/io/problem_io.hpp"
#include "acyclic/robot/robot_description.hpp"
#include "planner/plan_fixture.hpp"

#include "app/cli_runner.hpp"

using namespace acyclic;

namespace {
using CliRun = acyclic::test::ShellRun;
CliRun run(const std::string& args) { return acyclic::test::runCli(args); }
const std::string kProblem = std::string(ACYCLIC_TEST_DATA_DIR) + "/planner/hyq_flat.yaml";
}  // namespace

TEST(VerifyCli, ExitCodesAndMessages) {
  const auto dir = std::filesystem::temp_directory_path() / "acyclic_test_verify_cli";
  std::filesystem::create_directories(dir);
  test::HyqPlanFixture f;
  const Problem problem = loadProblem(kProblem);
  const RobotModel& m = problem.robot->model;
  const std::string good = (dir / "good.json").string(), bad = (dir / "bad.json").string();
  writePlan(f.plan, m, good);

  CliRun r = run("verify " + kProblem + " " + good);
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("2 states, 0 violations: valid"), std::string::npos) << r.out;

  f.plan.states[1].contacts.clear();  // all four contacts of state 0 broken at once, and nothing holds the robot
  writePlan(f.plan, m, bad);
  r = run("verify " + kProblem + " " + bad);
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("state 1: transition: 4 contacts broken and 0 created"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("state 1: equilibrium: no contact"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("INVALID"), std::string::npos) << r.out;

  r = run("verify " + kProblem + " " + (dir / "missing.json").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("missing.json: file not found"), std::string::npos) << r.out;
  r = run("verify " + kProblem + " " + kProblem);  // YAML is not JSON
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.out.find("malformed JSON"), std::string::npos) << r.out;
}

TEST(VerifyCli, ValidButIncompletePlanExitsOneUnlessAllowPartial) {
  const auto dir = std::filesystem::temp_directory_path() / "acyclic_test_verify_cli_partial";
  std::filesystem::create_directories(dir);
  test::HyqPlanFixture f;
  const Problem problem = loadProblem(kProblem);
  const std::string partial = (dir / "partial.json").string();
  f.plan.status = PlanStatus::ContactPlanningFailed;  // a failed run's plan: every state valid, the goal not reached
  writePlan(f.plan, problem.robot->model, partial);

  CliRun r = run("verify " + kProblem + " " + partial);
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("2 states, 0 violations: valid, incomplete (status: contact_planning_failed)"),
            std::string::npos)
      << r.out;
  r = run("verify " + kProblem + " " + partial + " --allow-partial");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("valid, incomplete (status: contact_planning_failed)"), std::string::npos) << r.out;
  r = run("verify " + kProblem + " " + partial + " -q");
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_TRUE(r.out.empty()) << r.out;

  // --allow-partial does not turn an invalid plan into a valid one.
  f.plan.states[1].contacts.clear();
  writePlan(f.plan, problem.robot->model, partial);
  r = run("verify " + kProblem + " " + partial + " --allow-partial");
  EXPECT_EQ(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("INVALID"), std::string::npos) << r.out;
}
