// A plan with a motion through its file: the planner-made motion of
// planner/motion_plan_fixture.hpp written, read back and verified; `acyclic verify` on the
// file prints the motion line and exits 1 on a motion violation.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "acyclic/io/plan_io.hpp"
#include "acyclic/planner/verify.hpp"
#include "app/cli_runner.hpp"
#include "planner/motion_plan_fixture.hpp"
#include "planner/report_dump.hpp"

using namespace acyclic;

TEST(VerifyMotionFile, RoundTripStillVerifies) {
  const test::HyqMotionFixture f;
  const RobotModel& m = f.problem.robot->model;
  const Plan back = readPlanFromString(planToJson(f.plan, m), "mem.json", m);
  ASSERT_EQ(back.motion.q.size(), f.plan.motion.q.size());
  ASSERT_EQ(back.motion.transitions.size(), 2u);
  EXPECT_EQ(back.motion.transitions[1].phases[0].contactsOf, 1);
  const VerifyReport r = verifyPlan(f.problem, back);
  EXPECT_TRUE(r.ok()) << test::dump(r);
  EXPECT_EQ(r.motionSamples, static_cast<int>(f.plan.motion.q.size()));
}

namespace {
// The fixture's problem as a problem file: the floor where the fixture put it, start and goal
// at the plan's first and last roots.
std::string motionProblemYaml(const test::HyqMotionFixture& f) {
  const Vec3 floor = f.problem.scene->obstacle(0).collisionObject().getTransform().translation();
  const Vec3 a = f.problem.start.position, b = f.problem.goal.position;
  char text[1024];
  std::snprintf(text, sizeof(text),
                "name: hyq_motion\nrobot: %s/robots/hyq/hyq.yaml\nobstacles:\n  - name: floor\n"
                "    box: {size: [4, 4, 0.1]}\n    pose: {xyz: [%.17g, %.17g, %.17g]}\n"
                "start: {root: {xyz: [%.17g, %.17g, %.17g]}}\ngoal: {root: {xyz: [%.17g, %.17g, %.17g]}}\n"
                "bounds:\n  position: {min: [-2, -2, 0], max: [2, 2, 1.5]}\n",
                ACYCLIC_DATA_DIR, floor.x(), floor.y(), floor.z(), a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
  return text;
}
}  // namespace

TEST(VerifyMotionFile, CliPrintsTheMotionLine) {
  test::HyqMotionFixture f;
  const RobotModel& m = f.problem.robot->model;
  const auto dir = std::filesystem::temp_directory_path() / "acyclic_test_verify_motion";
  std::filesystem::create_directories(dir);
  const std::string problem = (dir / "problem.yaml").string(), plan = (dir / "plan.json").string();
  std::ofstream(problem) << motionProblemYaml(f);
  writePlan(f.plan, m, plan);
  const int samples = static_cast<int>(f.plan.motion.q.size());
  char line[128];
  std::snprintf(line, sizeof(line), "motion: %d samples, %.2f s, 0 violations\n", samples, f.plan.motion.duration());
  test::ShellRun run = test::runCli("verify " + problem + " " + plan);
  EXPECT_EQ(run.code, 0) << run.out;
  EXPECT_NE(run.out.find(line), std::string::npos) << run.out;

  const int k = (f.plan.motion.transitions[1].begin + f.plan.motion.transitions[1].end) / 2;
  f.plan.motion.q[static_cast<std::size_t>(k)].z() -= 0.3;  // the trunk into the floor
  writePlan(f.plan, m, plan);
  run = test::runCli("verify " + problem + " " + plan);
  EXPECT_EQ(run.code, 1) << run.out;
  EXPECT_NE(run.out.find("state 2: motion: sample " + std::to_string(k) + " ("), std::string::npos) << run.out;
  const std::size_t at = run.out.find("motion: " + std::to_string(samples) + " samples");
  ASSERT_NE(at, std::string::npos) << run.out;
  EXPECT_LT(at, run.out.find(": 3 states, "));  // before the verdict line
  std::filesystem::remove_all(dir);
}

TEST(VerifyMotionFile, ExportWritesOneCsvRowPerSample) {
  const test::HyqMotionFixture f;
  const RobotModel& m = f.problem.robot->model;
  const auto dir = std::filesystem::temp_directory_path() / "acyclic_test_export_motion";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string plan = (dir / "plan.json").string(), csv = (dir / "motion.csv").string();
  writePlan(f.plan, m, plan);
  test::ShellRun run = test::runCli("export " + plan + " --csv " + csv);
  ASSERT_EQ(run.code, 0) << run.out;
  std::ifstream in(csv);
  std::string header, line;
  std::getline(in, header);
  EXPECT_EQ(header.rfind("time,root_x,root_y,root_z,root_qx,root_qy,root_qz,root_qw,", 0), 0u) << header;
  EXPECT_NE(header.find(",lf_haa_joint"), std::string::npos) << header;
  std::size_t rows = 0;
  std::string last;
  while (std::getline(in, line)) {
    ++rows;
    last = line;
  }
  EXPECT_EQ(rows, f.plan.motion.q.size());
  // The last row: time (n - 1) dt, then the last sample, as the plan file has them.
  const MotionTable t = readMotionTable(planToJson(f.plan, m), "mem.json");
  EXPECT_DOUBLE_EQ(std::stod(last.substr(0, last.find(','))), t.dt * static_cast<double>(rows - 1));
  EXPECT_DOUBLE_EQ(t.rows.back()[3], f.plan.motion.q.back()[2]);  // root_z
  // An existing file is kept unless --force; a plan without motion is bad input.
  run = test::runCli("export " + plan + " --csv " + csv);
  EXPECT_EQ(run.code, 2) << run.out;
  EXPECT_NE(run.out.find("exists; pass --force"), std::string::npos) << run.out;
  Plan without = f.plan;
  without.motion = Motion();
  writePlan(without, m, plan);
  run = test::runCli("export " + plan + " --csv " + csv + " --force");
  EXPECT_EQ(run.code, 2) << run.out;
  EXPECT_NE(run.out.find("the plan has no motion"), std::string::npos) << run.out;
  std::filesystem::remove_all(dir);
}
