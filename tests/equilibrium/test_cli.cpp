// Runs the built CLI (ACYCLIC_CLI_PATH) on tests/data/equilibrium/: one JSON line per case,
// exit 2 with one line naming the file and the field on malformed input.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "equilibrium/equilibrium_cases.hpp"

namespace {

struct CliRun {
  int code = -1;
  std::string out;  // stdout + stderr
};

CliRun runCli(const std::string& args, bool withStderr = true) {
  const std::string cmd = std::string("'") + ACYCLIC_CLI_PATH + "' " + args + (withStderr ? " 2>&1" : " 2>/dev/null");
  CliRun r;
  FILE* p = popen(cmd.c_str(), "r");
  if (!p) return r;
  char buf[4096];
  std::size_t n;
  while ((n = fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string data(const std::string& name) { return std::string(ACYCLIC_TEST_DATA_DIR) + "/equilibrium/" + name; }

class EquilibriumCli : public ::testing::Test {
 protected:
  void SetUp() override {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(ACYCLIC_CLI_PATH, ec))
      GTEST_SKIP() << "CLI not built (" << ACYCLIC_CLI_PATH << "): build the acyclic_cli target";
  }
};

TEST_F(EquilibriumCli, OneJsonLinePerCase) {
  for (const char* backend : {"dense", "clp", "clp_dual"}) {
    const CliRun r = runCli("equilibrium --backend " + std::string(backend) + " '" + data("good.json") + "'", false);
    ASSERT_EQ(r.code, 0) << r.out;
    std::istringstream in(r.out);
    std::vector<nlohmann::json> lines;
    for (std::string line; std::getline(in, line);) lines.push_back(nlohmann::json::parse(line));
    ASSERT_EQ(lines.size(), 4u) << r.out;
    EXPECT_EQ(lines[0]["id"], 0);
    EXPECT_NEAR(lines[0]["b0"].get<double>(), 50 * 9.81 * std::sqrt(1.25) / 16, 1e-7) << backend;
    EXPECT_NEAR(lines[0]["robustness"].get<double>(), 1.6 * lines[0]["b0"].get<double>(), 1e-9);
    EXPECT_EQ(lines[0]["equilibrium"], true);
    EXPECT_EQ(lines[1]["id"], "outside");
    EXPECT_LT(lines[1]["b0"].get<double>(), 0.0);
    EXPECT_EQ(lines[1]["equilibrium"], false);
    EXPECT_TRUE(lines[2]["b0"].is_null());
    EXPECT_EQ(lines[2]["status"], "infeasible");
    EXPECT_EQ(lines[2]["equilibrium"], false);
    EXPECT_EQ(lines[3]["status"], "unbounded");
    EXPECT_EQ(lines[3]["equilibrium"], true);
  }
}

TEST_F(EquilibriumCli, MalformedInputExitsTwoNamingFileAndField) {
  const std::pair<const char*, const char*> cases[] = {
      {"bad_missing_mass.json", "bad_missing_mass.json: cases[0].mass: missing field"},
      {"bad_normal_size.json", "bad_normal_size.json: cases[0].contacts[1].n: expected an array of 3 finite numbers"},
      {"bad_nan.json", "bad_nan.json: invalid JSON: "},
      {"bad_overflow.json", "bad_overflow.json: invalid JSON: "},
      {"bad_mu.json", "bad_mu.json: cases[0].mu: friction coefficient must be finite and > 0, got 0.000000"},
      {"bad_zero_normal.json", "bad_zero_normal.json: cases[0].contacts[0].n: contact normal has zero length"},
      {"bad_cases_not_array.json", "bad_cases_not_array.json: cases: expected an array of cases"},
  };
  for (const auto& [file, expected] : cases) {
    const CliRun r = runCli("equilibrium '" + data(file) + "'");
    EXPECT_EQ(r.code, 2) << file << ": " << r.out;
    EXPECT_NE(r.out.find(expected), std::string::npos) << file << ": " << r.out;
    EXPECT_EQ(r.out.find('\n'), r.out.size() - 1) << "one line only: " << r.out;
  }
  const CliRun missing = runCli("equilibrium '" + data("no_such_file.json") + "'");
  EXPECT_EQ(missing.code, 2);
  EXPECT_NE(missing.out.find("no_such_file.json"), std::string::npos) << missing.out;
  const CliRun backend = runCli("equilibrium --backend qpoases '" + data("good.json") + "'");
  EXPECT_EQ(backend.code, 2);
  EXPECT_NE(backend.out.find("backend: expected 'dense', 'clp' or 'clp_dual', got 'qpoases'"), std::string::npos)
      << backend.out;
}

TEST_F(EquilibriumCli, SharedCasesVerdicts) {
  const std::string file = acyclic::testing::sharedCasesPath();
  if (file.empty())
    GTEST_SKIP() << "equilibrium/cases.json not found (set ACYCLIC_EXTERNAL_DATA, docs/testing.md): skipped";
  const CliRun r = runCli("equilibrium '" + file + "'", false);
  ASSERT_EQ(r.code, 0);
  std::ifstream in(file);
  const auto doc = nlohmann::json::parse(in);
  std::istringstream lines(r.out);
  std::size_t i = 0;
  for (std::string line; std::getline(lines, line); ++i) {
    const auto j = nlohmann::json::parse(line);
    ASSERT_LT(i, doc["cases"].size());
    EXPECT_EQ(j["id"], doc["cases"][i]["id"]);
    EXPECT_EQ(j["equilibrium"], doc["cases"][i]["equilibrium_lp"]) << "case " << i;
  }
  EXPECT_EQ(i, 2000u);
}

}  // namespace
