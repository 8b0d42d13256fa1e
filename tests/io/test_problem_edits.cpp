// Problem-file `edits` (docs/problem-format.md): parsed in order, validated against the scene
// as it will be when each is applied.
#include <gtest/gtest.h>

#include "acyclic/core/error.hpp"
#include "acyclic/io/problem_io.hpp"
#include "acyclic/scene/scene.hpp"

using namespace acyclic;

namespace {
const std::string kBase = std::string(ACYCLIC_DATA_DIR) + "/problems/";
std::string problemWith(const std::string& edits) {
  return "robot: ../robots/hrp2/hrp2.yaml\n"
         "scene: ../scenes/stairs.yaml\n"
         "limbs: [rleg, lleg, rarm]\n"
         "start: {root: {xyz: [0, 0, 0.6487]}}\n"
         "goal: {root: {xyz: [2.1, 0, 1.0987]}}\n"
         "bounds: {position: {min: [-0.5, -0.5, 0.55], max: [2.6, 0.5, 1.2]}}\n"
         "edits:\n" +
         edits;
}
std::string editErrorOf(const std::string& text) {
  try {
    loadProblemFromString(text, kBase + "inline.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no InputError)";
}
}  // namespace

TEST(ProblemEdits, ParsedInOrder) {
  const Problem p =
      loadProblemFromString(problemWith("  - at: {state: 3}\n"
                                        "    remove: [step1]\n"
                                        "    add:\n"
                                        "      - {name: step1, box: {size: [0.3, 1, 0.1]}, pose: {xyz: "
                                        "[1.15, 0, 0.05]}}\n"
                                        "  - name: rail_moved\n"
                                        "    at: {x: 1.2}\n"
                                        "    move: [{name: handrail, pose: {xyz: [1.3, -0.65, 1.175]}}]\n"),
                            kBase + "inline.yaml");
  ASSERT_EQ(p.edits.size(), 2u);
  EXPECT_EQ(p.edits[0].name, "edit1");
  EXPECT_EQ(p.edits[0].atState, 3);
  ASSERT_EQ(p.edits[0].operations.size(), 2u);
  EXPECT_EQ(p.edits[0].operations[0].kind, SceneEdit::Kind::Remove);
  EXPECT_EQ(p.edits[0].operations[1].kind, SceneEdit::Kind::Add);
  ASSERT_TRUE(p.edits[0].operations[1].obstacle);
  EXPECT_NEAR(p.edits[0].operations[1].obstacle->bounds().max().z(), 0.1, 1e-12);
  EXPECT_EQ(p.edits[1].name, "rail_moved");
  EXPECT_EQ(p.edits[1].atState, -1);
  EXPECT_DOUBLE_EQ(p.edits[1].atX, 1.2);
  EXPECT_EQ(p.edits[1].operations[0].kind, SceneEdit::Kind::Move);
  // The problem's scene is the scene before any edit.
  EXPECT_TRUE(p.scene->contains("step1"));
  EXPECT_NEAR(p.scene->obstacle("step1").bounds().max().z(), 0.15, 1e-12);
}

TEST(ProblemEdits, Errors) {
  EXPECT_NE(editErrorOf(problemWith("  - at: {state: 3}\n    remove: [stepone]\n")).find("unknown obstacle 'stepone'"),
            std::string::npos);
  // Removed by the first edit: unknown to the second.
  EXPECT_NE(editErrorOf(problemWith("  - at: {state: 1}\n    remove: [step1]\n"
                                    "  - at: {state: 2}\n    move: [{name: step1, pose: {xyz: [0, 0, 0]}}]\n"))
                .find("edits[1].move[0] (line"),
            std::string::npos);
  EXPECT_NE(editErrorOf(problemWith("  - at: {state: 1}\n    add: [{name: floor, box: {size: [1, 1, 1]}}]\n"))
                .find("cannot add obstacle 'floor'"),
            std::string::npos);
  EXPECT_NE(editErrorOf(problemWith("  - at: {state: 1, x: 2}\n    remove: [step1]\n")).find("exactly one of 'state'"),
            std::string::npos);
  EXPECT_NE(editErrorOf(problemWith("  - at: {state: 1}\n")).find("at least one of remove, move, add"),
            std::string::npos);
  EXPECT_NE(editErrorOf(problemWith("  - at: {state: 1}\n    delete: [step1]\n")).find("unknown key"),
            std::string::npos);
}

TEST(ProblemEdits, ShippedReplanningStory) {
  const Problem p = loadProblem(kBase + "hrp2_replanning.yaml");
  ASSERT_EQ(p.edits.size(), 3u);
  EXPECT_EQ(p.edits[0].name, "stair_added");
  EXPECT_EQ(p.edits[1].operations.size(), 3u);
  EXPECT_EQ(p.edits[2].operations.size(), 2u);
}
