#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "acyclic/core/error.hpp"
#include "acyclic/core/limits.hpp"
#include "acyclic/io/plan_io.hpp"
#include "acyclic/robot/robot_description.hpp"
#include "planner/plan_fixture.hpp"

using namespace acyclic;

TEST(PlanIo, RoundTripIsByteIdentical) {
  const test::HyqPlanFixture f;
  const RobotModel& m = f.problem.robot->model;
  const std::string a = planToJson(f.plan, m);
  const Plan back = readPlanFromString(a, "mem.json", m);
  EXPECT_EQ(planToJson(back, m), a);
  ASSERT_EQ(back.states.size(), 2u);
  EXPECT_EQ(back.states[1].broke, "rh");
  EXPECT_EQ(back.states[0].contacts.size(), 4u);
  EXPECT_TRUE(back.states[0].q.isApprox(f.plan.states[0].q, 1e-15));
}

TEST(PlanIo, WriteIsAtomicAndReadable) {
  const test::HyqPlanFixture f;
  const RobotModel& m = f.problem.robot->model;
  const auto dir = std::filesystem::temp_directory_path() / "acyclic_test_plan_io";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "plan.json").string();
  writePlan(f.plan, m, path);
  EXPECT_EQ(readPlan(path, m).states.size(), 2u);
  for (const auto& e : std::filesystem::directory_iterator(dir))
    EXPECT_EQ(e.path().filename().string().find(".tmp."), std::string::npos) << "temporary file left behind";
}

TEST(PlanIo, BadPlansNameTheField) {
  const test::HyqPlanFixture f;
  const RobotModel& m = f.problem.robot->model;
  auto err = [&](const std::string& text) {
    try {
      readPlanFromString(text, "p.json", m);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("<no error>");
  };
  EXPECT_EQ(err("{").rfind("p.json: malformed JSON", 0), 0u);
  EXPECT_EQ(err("{\"format\": \"x\"}"), "p.json: not an acyclic plan (format field)");
  std::string text = planToJson(f.plan, m);
  std::string bad = text;
  bad.replace(bad.find("\"lf_haa_joint\""), 14, "\"no_such_joint\"");
  EXPECT_NE(err(bad).find("states[0].q.joints.no_such_joint: unknown joint 'no_such_joint'"), std::string::npos)
      << err(bad);
  bad = text;
  bad.replace(bad.find("\"robot\": \"hyq\""), 14, "\"robot\": \"hrp2\"");
  EXPECT_NE(err(bad).find("plan is for robot 'hrp2'"), std::string::npos) << err(bad);
  // Inputs that used to escape as JSON type errors or undefined behaviour (issue 9, fuzz/).
  bad = text;
  bad.replace(bad.find("\"seed\": 1"), 9, "\"seed\": 1e30");
  EXPECT_NE(err(bad).find("seed: expected an integer seed >= 0"), std::string::npos) << err(bad);
  bad = text;
  bad.replace(bad.find("\"seed\": 1"), 9, "\"seed\": 0.1E74533");  // out of range: not a parse_error
  EXPECT_NE(err(bad).find("p.json: malformed JSON"), std::string::npos) << err(bad);
  bad = text;
  bad.replace(bad.find("\"seed\": 1"), 9, "\"seed\": -1");
  EXPECT_NE(err(bad).find("seed: expected an integer seed >= 0"), std::string::npos) << err(bad);
  bad = text;
  bad.replace(bad.find("\"waypoints\": ["), 14, "\"waypoints\": {\"a\": 1}, \"x\": [");
  EXPECT_NE(err(bad).find("guide.waypoints: expected an array"), std::string::npos) << err(bad);
  bad = text;
  bad.replace(bad.find("\"waypoints\": ["), 14, "\"waypoints\": 5, \"x\": [");
  EXPECT_NE(err(bad).find("guide.waypoints: expected an array"), std::string::npos) << err(bad);
  bad = text;
  bad.replace(bad.find("\"status\": \"solved\""), 18, "\"status\": \"partial\"");
  EXPECT_NE(err(bad).find("status: unknown plan status 'partial', expected one of: solved, guide_failed, "
                          "contact_planning_failed, time_limit, invalid_start, invalid_goal, stopped"),
            std::string::npos)
      << err(bad);
}

// One vocabulary: every status reads back from its name, nothing else parses.
TEST(PlanIo, StatusNamesRoundTrip) {
  for (const PlanStatus s :
       {PlanStatus::Solved, PlanStatus::GuideFailed, PlanStatus::ContactPlanningFailed, PlanStatus::TimeLimit,
        PlanStatus::InvalidStart, PlanStatus::InvalidGoal, PlanStatus::Stopped}) {
    PlanStatus back = s == PlanStatus::Solved ? PlanStatus::Stopped : PlanStatus::Solved;
    ASSERT_TRUE(parse(toString(s), back)) << toString(s);
    EXPECT_EQ(back, s);
  }
  PlanStatus unchanged = PlanStatus::TimeLimit;
  EXPECT_FALSE(parse("Solved", unchanged));
  EXPECT_FALSE(parse("invalid start", unchanged));
  EXPECT_FALSE(parse("", unchanged));
  EXPECT_EQ(unchanged, PlanStatus::TimeLimit);
}

TEST(PlanIo, SeedsRoundTripExactly) {
  test::HyqPlanFixture f;
  const RobotModel& m = f.problem.robot->model;
  f.plan.seed = (1ULL << 60) + 1;  // not a double
  EXPECT_EQ(readPlanFromString(planToJson(f.plan, m), "p.json", m).seed, (1ULL << 60) + 1);
}

TEST(PlanIo, UnboundedRobustnessRoundTripsAsNull) {
  test::HyqPlanFixture f;
  const RobotModel& m = f.problem.robot->model;
  f.plan.states[0].b0 = std::numeric_limits<double>::infinity();
  f.plan.states[0].robustness = std::numeric_limits<double>::infinity();
  const std::string text = planToJson(f.plan, m);
  EXPECT_NE(text.find("\"b0\": null"), std::string::npos);
  const Plan back = readPlanFromString(text, "mem.json", m);
  EXPECT_TRUE(std::isinf(back.states[0].b0) && back.states[0].b0 > 0);
  EXPECT_TRUE(std::isinf(back.states[0].robustness));
  EXPECT_EQ(planToJson(back, m), text);
}

// Resource policy: a plan file with more guide waypoints than the limit is bad input naming the
// field (the list is refused before it is read).
TEST(PlanIo, TooManyGuideWaypointsIsAnError) {
  const test::HyqPlanFixture f;
  const RobotModel& m = f.problem.robot->model;
  std::string text = planToJson(f.plan, m);
  const std::size_t at = text.find("\"waypoints\": [");
  ASSERT_NE(at, std::string::npos);
  std::string many = "\"waypoints\": [";
  for (int i = 0; i <= limits::kMaxKeyConfigurations; ++i) many += i ? ",0" : "0";
  text.replace(at, std::string("\"waypoints\": [").size(), many + (text[at + 14] == ']' ? "" : ","));
  try {
    readPlanFromString(text, "p.json", m);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("guide.waypoints: more than 100000 entries"), std::string::npos) << e.what();
  }
}

namespace {
// The fixture's two states joined by a made-up motion of three samples and two phases.
Plan withMotion(const test::HyqPlanFixture& f) {
  Plan p = f.plan;
  p.motion.dt = 0.04;
  p.motion.q = {f.plan.states[0].q, 0.5 * (f.plan.states[0].q + f.plan.states[1].q), f.plan.states[1].q};
  p.motion.q[1].segment<4>(3).normalize();
  TransitionMotion t;
  t.from = 0;
  t.to = 1;
  t.begin = 0;
  t.end = 2;
  MotionPhase shift;
  shift.begin = 0;
  shift.end = 1;
  shift.held = {"lf", "rf", "lh", "rh"};
  MotionPhase lift = shift;
  lift.kind = MotionPhaseKind::Lift;
  lift.begin = 1;
  lift.end = 2;
  lift.limb = "rh";
  lift.held = {"lf", "rf", "lh"};
  t.phases = {shift, lift};
  p.motion.transitions.push_back(t);
  return p;
}
}  // namespace

TEST(PlanIo, MotionRoundTripsByteIdentical) {
  const test::HyqPlanFixture f;
  const RobotModel& m = f.problem.robot->model;
  const std::string a = planToJson(withMotion(f), m);
  EXPECT_NE(a.find("\"motion\":"), std::string::npos);
  const Plan back = readPlanFromString(a, "mem.json", m);
  EXPECT_EQ(planToJson(back, m), a);
  ASSERT_EQ(back.motion.q.size(), 3u);
  EXPECT_DOUBLE_EQ(back.motion.duration(), 0.08);
  ASSERT_EQ(back.motion.transitions.size(), 1u);
  ASSERT_EQ(back.motion.transitions[0].phases.size(), 2u);
  EXPECT_EQ(back.motion.transitions[0].phases[1].kind, MotionPhaseKind::Lift);
  EXPECT_EQ(back.motion.transitions[0].phases[1].limb, "rh");
  EXPECT_EQ(back.motion.transitions[0].phases[1].held.size(), 3u);
  EXPECT_TRUE(back.motion.q[1].isApprox(withMotion(f).motion.q[1], 1e-15));
  // Without motion the plan has no motion section.
  EXPECT_EQ(planToJson(f.plan, m).find("\"motion\""), std::string::npos);
}

TEST(PlanIo, BadMotionsNameTheField) {
  const test::HyqPlanFixture f;
  const RobotModel& m = f.problem.robot->model;
  const std::string good = planToJson(withMotion(f), m);
  auto errorOf = [&](const std::string& from, const std::string& to) {
    std::string text = good;
    const auto at = text.find(from);
    if (at == std::string::npos) return std::string("pattern not found: ") + from;
    text.replace(at, from.size(), to);
    try {
      readPlanFromString(text, "mem.json", m);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(errorOf("\"kind\":\"lift\"", "\"kind\":\"hop\"").find("motion.transitions[0].phases[1].kind"),
            std::string::npos);
  EXPECT_NE(errorOf("\"dt\": 0.04", "\"dt\": -1").find("motion.dt"), std::string::npos);
  EXPECT_NE(errorOf("\"root_x\"", "\"x\"").find("motion.configuration[0]"), std::string::npos);
  EXPECT_NE(errorOf("\"end\":2", "\"end\":7").find("motion.transitions[0].end"), std::string::npos);
}
