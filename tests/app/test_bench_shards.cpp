// Campaigns that shard (`acyclic bench --shard I/K`, `acyclic bench --merge`): four merged
// shards give the summary of one unsharded run, timings aside; missing, duplicated or foreign
// records and bad --shard values are bad input.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "app/cli_runner.hpp"

namespace {
const std::string kShardProblem = std::string(ACYCLIC_DATA_DIR) + "/problems/hrp2_stairs.yaml";

nlohmann::ordered_json readJsonFile(const std::filesystem::path& p) {
  std::ifstream in(p);
  return nlohmann::ordered_json::parse(in);
}

// Removes every "ms" member (the timings) at any depth.
void dropTimings(nlohmann::ordered_json& j) {
  if (j.is_object()) {
    j.erase("ms");
    for (auto& [k, v] : j.items()) dropTimings(v);
  } else if (j.is_array()) {
    for (auto& v : j) dropTimings(v);
  }
}

// The printed summary without the rows of the timing table.
std::string withoutTimingRows(const std::string& out) {
  std::istringstream in(out);
  std::string line, kept;
  while (std::getline(in, line)) {
    bool timing = false;
    for (const char* c : {"| guide ", "| contacts ", "| motion ", "| equilibrium |", "| collision |", "| ik ",
                          "| total ", "| per_step "})
      if (line.rfind(c, 0) == 0 && line.find('%') == std::string::npos) timing = true;
    if (!timing) kept += line + "\n";
  }
  return kept;
}
}  // namespace

TEST(BenchShards, FourMergedShardsEqualOneRun) {
  const auto dir = std::filesystem::temp_directory_path() / "acyclic_test_bench_shards";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string common = "bench " + kShardProblem + " --runs 10 --seed 5 --verify";
  const auto one = acyclic::test::runCli(common + " -o " + (dir / "one.json").string());
  ASSERT_LE(one.code, 1) << one.out;
  std::string parts;
  for (int i = 0; i < 4; ++i) {
    const std::string part = (dir / ("part" + std::to_string(i) + ".jsonl")).string();
    const auto r = acyclic::test::runCli(common + " --shard " + std::to_string(i) + "/4 -o " + part);
    ASSERT_LE(r.code, 1) << r.out;
    // Runs k = i, i+4, ... of 10: seeds 5 + k, one JSON line each.
    std::ifstream in(part);
    std::string line;
    int lines = 0;
    while (std::getline(in, line)) {
      const auto rec = nlohmann::json::parse(line);
      EXPECT_EQ((rec["seed"].get<int>() - 5) % 4, i) << line;
      EXPECT_EQ(rec["shard"], std::to_string(i) + "/4");
      EXPECT_EQ(rec["runs"], 10);
      ++lines;
    }
    EXPECT_EQ(lines, i < 2 ? 3 : 2) << part;
    parts += " " + part;
  }
  const auto merged = acyclic::test::runCli("bench --merge" + parts + " -o " + (dir / "merged.json").string());
  EXPECT_EQ(merged.code, one.code) << merged.out;
  nlohmann::ordered_json a = readJsonFile(dir / "one.json"), b = readJsonFile(dir / "merged.json");
  EXPECT_EQ(a["runs"], 10);
  EXPECT_EQ(a["per_run"].size(), 10u);
  EXPECT_TRUE(a.contains("verified"));
  dropTimings(a);
  dropTimings(b);
  EXPECT_EQ(a.dump(1), b.dump(1));
  EXPECT_EQ(withoutTimingRows(one.out), withoutTimingRows(merged.out));
  EXPECT_NE(merged.out.find("10 runs from seed 5"), std::string::npos) << merged.out;

  // A shard without -o writes its JSON lines on stdout, nothing else.
  const auto toStdout = acyclic::test::runCli(common + " --shard 3/4 2>/dev/null");
  std::istringstream lines(toStdout.out);
  std::string line;
  int n = 0;
  while (std::getline(lines, line)) {
    EXPECT_TRUE(nlohmann::json::parse(line).is_object()) << line;
    ++n;
  }
  EXPECT_EQ(n, 2);
}

TEST(BenchShards, MergeRejectsIncompleteOrMixedCampaigns) {
  const auto dir = std::filesystem::temp_directory_path() / "acyclic_test_bench_shards_bad";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string p0 = (dir / "p0.jsonl").string(), p1 = (dir / "p1.jsonl").string(),
                    other = (dir / "other.jsonl").string();
  ASSERT_LE(acyclic::test::runCli("bench " + kShardProblem + " --runs 4 --shard 0/2 -o " + p0).code, 1);
  ASSERT_LE(acyclic::test::runCli("bench " + kShardProblem + " --runs 4 --shard 1/2 -o " + p1).code, 1);
  ASSERT_LE(acyclic::test::runCli("bench " + kShardProblem + " --runs 5 --shard 1/2 -o " + other).code, 1);

  auto r = acyclic::test::runCli("bench --merge " + p0);  // shard 1 forgotten
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("the shards hold 2 of the campaign's 4 runs: seed 1 (run 1) is missing"), std::string::npos)
      << r.out;
  r = acyclic::test::runCli("bench --merge " + p0 + " " + p1 + " " + p1);  // a shard twice
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("also at " + p1 + ":1"), std::string::npos) << r.out;
  r = acyclic::test::runCli("bench --merge " + p0 + " " + other);  // another campaign (5 runs)
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("another campaign"), std::string::npos) << r.out;
  { std::ofstream(dir / "junk.jsonl") << "{\"seed\": 1}\n"; }
  r = acyclic::test::runCli("bench --merge " + (dir / "junk.jsonl").string());
  EXPECT_EQ(r.code, 2) << r.out;
  EXPECT_NE(r.out.find("junk.jsonl: line 1: missing 'problem'"), std::string::npos) << r.out;
  r = acyclic::test::runCli("bench --merge " + p0 + " " + p1);
  EXPECT_LE(r.code, 1) << r.out;
  EXPECT_NE(r.out.find("4 runs from seed 0"), std::string::npos) << r.out;

  for (const char* bad : {"4/4", "1/0", "-1/2", "1", "a/b", "1/2x"}) {
    r = acyclic::test::runCli("bench " + kShardProblem + " --runs 4 --shard " + std::string(bad));
    EXPECT_EQ(r.code, 2) << bad << "\n" << r.out;
  }
  r = acyclic::test::runCli("bench " + kShardProblem + " --merge " + p0 + " " + p1);  // PROBLEM comes from the records
  EXPECT_EQ(r.code, 2) << r.out;
  r = acyclic::test::runCli("bench --runs 3");  // no PROBLEM
  EXPECT_EQ(r.code, 2) << r.out;
}
