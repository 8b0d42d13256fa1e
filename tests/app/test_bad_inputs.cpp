// The bad-input corpus of tests/data/bad (cases.txt): every malformed or inconsistent input
// gets exit code 2 and exactly one line on stderr naming the file and the problem; a start in
// collision is a planning failure (exit 1) that says why; `verify` of a plan that does not
// match its problem (another robot, missing joints, wrong extra root joints) is bad input too.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli_runner.hpp"

namespace {

struct Case {
  int exit = 0;
  std::string command, file, expected;
};

std::vector<Case> readCases(const std::string& dir) {
  std::vector<Case> out;
  std::ifstream in(dir + "/cases.txt");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> parts;
    std::stringstream ss(line);
    std::string p;
    while (std::getline(ss, p, '|')) parts.push_back(p);
    if (parts.size() != 4) continue;
    out.push_back({std::stoi(parts[0]), parts[1], parts[2], parts[3]});
  }
  return out;
}

struct Output {
  int code;
  std::string out, err;
};

// Runs the CLI in `dir` with stdout and stderr captured separately.
Output runIn(const std::string& dir, const std::string& args, const std::string& errFile) {
  const std::string cmd = "cd '" + dir + "' && " + ACYCLIC_CLI_PATH + " " + args + " 2>'" + errFile + "'";
  const acyclic::test::ShellRun r = acyclic::test::runShell(cmd);
  std::ifstream e(errFile);
  std::stringstream err;
  err << e.rdbuf();
  return {r.code, r.out, err.str()};
}

}  // namespace

TEST(BadInputs, CorpusGivesOneLineErrorsAndExitCode2) {
  const std::string dir = std::string(ACYCLIC_TEST_DATA_DIR) + "/bad";
  const std::vector<Case> cases = readCases(dir);
  ASSERT_GE(cases.size(), 30u) << "the corpus should hold at least 30 cases";
  const auto tmp = std::filesystem::temp_directory_path() / "acyclic_test_bad_inputs";
  std::filesystem::create_directories(tmp);
  const std::string errFile = (tmp / "stderr.txt").string();
  for (const Case& c : cases) {
    SCOPED_TRACE(c.file);
    const std::string planOut = (tmp / "plan.json").string();
    std::filesystem::remove(planOut);
    const std::string args =
        c.command == "plan" ? "plan " + c.file + " -o '" + planOut + "' --time-limit 20" : c.command + " " + c.file;
    const Output r = runIn(dir, args, errFile);
    EXPECT_EQ(r.code, c.exit) << r.out << r.err;
    if (c.exit == 2) {
      // One line, starting "acyclic: error: ", naming a file and the expected problem.
      EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
      EXPECT_EQ(r.err.rfind("acyclic: error: ", 0), 0u) << r.err;
      EXPECT_NE(r.err.find(c.expected), std::string::npos) << r.err;
      EXPECT_TRUE(r.err.find(".yaml") != std::string::npos || r.err.find(".urdf") != std::string::npos ||
                  r.err.find(".stl") != std::string::npos || r.err.find(".obj") != std::string::npos ||
                  r.err.find(".json") != std::string::npos)
          << "the message names no file: " << r.err;
      EXPECT_FALSE(std::filesystem::exists(planOut)) << "bad input must not write a plan";
    } else {
      EXPECT_NE((r.out + r.err).find(c.expected), std::string::npos) << r.out << r.err;
    }
  }
}
