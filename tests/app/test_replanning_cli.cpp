// `acyclic plan` of the shipped replanning story (data/problems/hrp2_replanning.yaml): every
// plan written, each prefix kept byte for byte, each plan valid against its edited scene.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>

#include "app/cli_runner.hpp"

namespace {
using CliRun = acyclic::test::ShellRun;
using acyclic::test::runCli;
nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}
const std::string kStory = std::string(ACYCLIC_DATA_DIR) + "/problems/hrp2_replanning.yaml";
}  // namespace

TEST(ReplanningCli, WholeStoryWritesAndVerifiesEveryPlan) {
  const auto dir = std::filesystem::temp_directory_path() / "acyclic_test_replanning_cli";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string plan = (dir / "story.json").string();
  const CliRun r = runCli("plan " + kStory + " -o " + plan);
  ASSERT_EQ(r.code, 0) << r.out;
  const std::string files[] = {plan, (dir / "story.edit1.json").string(), (dir / "story.edit2.json").string(),
                               (dir / "story.edit3.json").string()};
  for (const std::string& f : files) ASSERT_TRUE(std::filesystem::exists(f)) << f << "\n" << r.out;
  EXPECT_NE(r.out.find("edit 2 (stones_removed) at state"), std::string::npos) << r.out;
  for (int i = 0; i < 4; ++i) {
    const CliRun v = runCli("verify " + kStory + " " + files[i]);
    EXPECT_EQ(v.code, 0) << files[i] << "\n" << v.out;
    if (i > 0) {
      EXPECT_NE(v.out.find("scene with edits 1.." + std::to_string(i)), std::string::npos) << v.out;
    }
  }
  for (int i = 1; i < 4; ++i) {
    const nlohmann::json before = readJson(files[i - 1]), after = readJson(files[i]);
    EXPECT_EQ(after["counters"]["scene_edits"], i);
    const int k = after["counters"]["replanned_from_state"];
    ASSERT_GE(k, 1);
    ASSERT_LT(k, static_cast<int>(before["states"].size()));
    for (int s = 0; s <= k; ++s) EXPECT_EQ(after["states"][s].dump(), before["states"][s].dump()) << "state " << s;
    EXPECT_EQ(after["status"], "solved");
  }
  // The last plan was made for the edited scene: against the scene without edits (--edits 0)
  // it is invalid (it walks through the added stair).
  const CliRun stale = runCli("verify " + kStory + " " + files[3] + " --edits 0");
  EXPECT_EQ(stale.code, 1) << stale.out;
}

TEST(ReplanningCli, RefusesToOverwriteEditPlansAndChecksEditCount) {
  const auto dir = std::filesystem::temp_directory_path() / "acyclic_test_replanning_cli2";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream((dir / "hrp2_replanning.plan.edit2.json").string()) << "{}";
  const std::string cd = "cd " + dir.string() + " && ";
  const std::string cmd = cd + std::string(ACYCLIC_CLI_PATH) + " plan " + kStory + " 2>&1";
  const CliRun r = acyclic::test::runShell(cmd);
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("hrp2_replanning.plan.edit2.json"), std::string::npos) << r.out;
  EXPECT_FALSE(std::filesystem::exists(dir / "hrp2_replanning.plan.json"));
  // --edits beyond the problem's edits is bad input.
  const std::string stairs = (dir / "stairs.json").string();
  ASSERT_EQ(runCli("plan " + std::string(ACYCLIC_DATA_DIR) + "/problems/hrp2_stairs.yaml -o " + stairs).code, 0);
  const CliRun v = runCli("verify " + kStory + " " + stairs + " --edits 7");
  EXPECT_EQ(v.code, 2) << v.out;
  EXPECT_NE(v.out.find("the plan was made after 7 scene edits, the problem has 3"), std::string::npos) << v.out;
}
