// `acyclic calibrate` as a user runs it: table, JSON, exit codes.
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
const std::string kStairs = std::string(ACYCLIC_DATA_DIR) + "/problems/hrp2_stairs.yaml";
}  // namespace

TEST(CalibrateCli, TableAndJson) {
  const auto dir = std::filesystem::temp_directory_path() / "acyclic_test_calibrate_cli";
  std::filesystem::create_directories(dir);
  const std::string json = (dir / "cal.json").string();
  const CliRun r = runCli("calibrate " + kStairs + " --scales 1,1.2 --samples 150 --seed 4 --json " + json);
  ASSERT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("| s | 1 | 1.2 |"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("| sensitivity |"), std::string::npos) << r.out;
  std::ifstream in(json);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["samples"], 150);
  EXPECT_EQ(j["seed"], 4);
  ASSERT_EQ(j["rows"].size(), 2u);
  for (const auto& row : j["rows"]) {
    EXPECT_EQ(row["in_reach"].get<long>() + row["out_of_reach"].get<long>(), 150);
    const long inReach = row["in_reach"], gen = row["generated_in_reach"];
    if (inReach > 0) {
      EXPECT_DOUBLE_EQ(row["sensitivity"].get<double>(), static_cast<double>(gen) / inReach);
    }
    // The misses inside C_reach, by reason, add up.
    long missed = 0;
    for (const auto& [reason, n] : row["missed_in_reach"].items()) missed += n.get<long>();
    EXPECT_EQ(missed, inReach - gen) << row.dump();
  }
  EXPECT_NE(r.out.find("| in C_reach but none generated: trunk hits / no candidates"), std::string::npos) << r.out;
  // Same seed, same numbers.
  const std::string json2 = (dir / "cal2.json").string();
  ASSERT_EQ(runCli("calibrate " + kStairs + " --scales 1,1.2 --samples 150 --seed 4 --json " + json2).code, 0);
  std::ifstream in2(json2);
  const nlohmann::json j2 = nlohmann::json::parse(in2);
  EXPECT_EQ(j2["rows"], j["rows"]);
}

TEST(CalibrateCli, BadInputExitsTwo) {
  CliRun r = runCli("calibrate " + kStairs + " --scales 1,abc --samples 10");
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("scales"), std::string::npos) << r.out;
  r = runCli("calibrate " + kStairs + " --scales 0.8 --samples 10");
  EXPECT_EQ(r.code, 2) << r.out;
  r = runCli("calibrate " + kStairs + " --samples 0");
  EXPECT_EQ(r.code, 2) << r.out;
  r = runCli("calibrate /nonexistent/problem.yaml --samples 10");
  EXPECT_EQ(r.code, 2) << r.out;
  r = runCli("calibrate --help");
  EXPECT_EQ(r.code, 0) << r.out;
  EXPECT_NE(r.out.find("--samples"), std::string::npos) << r.out;
}
