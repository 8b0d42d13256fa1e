// The bad-input corpus of tests/data/bad (cases.txt): every malformed or inconsistent input
// gets exit code 2 and exactly one line on stderr naming the file and the problem; a start in
// collision is a planning failure (exit 1) that says why; `verify` of a plan that does not
// match its problem (another robot, missing joints, wrong extra root joints) is bad input too.
#include <gtest/gtest.h>
#include <sys/stat.h>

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
// `args` follow the CLI, or are the whole command when `cli` is false.
Output runIn(const std::string& dir, const std::string& args, const std::string& errFile, bool cli = true) {
  const std::string cmd = "cd '" + dir + "' && " + (cli ? std::string(ACYCLIC_CLI_PATH) + " " : std::string()) + args +
                          " 2>'" + errFile + "'";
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
                  r.err.find(".json") != std::string::npos || r.err.find(".srdf") != std::string::npos)
          << "the message names no file: " << r.err;
      EXPECT_FALSE(std::filesystem::exists(planOut)) << "bad input must not write a plan";
    } else {
      EXPECT_NE((r.out + r.err).find(c.expected), std::string::npos) << r.out << r.err;
    }
  }
}

// Command-line flags and special files (issue 20): each refused with exit 2 and one line
// before any planning, under `timeout` so that a regression to blocking shows as a failure.
TEST(BadInputs, FlagsOutputsAndSpecialFilesAreBadInput) {
  const auto tmp = std::filesystem::temp_directory_path() / "acyclic_test_bad_flags";
  std::filesystem::create_directories(tmp);
  const std::string dir = tmp.string();
  const std::string problem = std::string(ACYCLIC_DATA_DIR) + "/problems/hrp2_stairs.yaml";
  const std::string plan = std::string(ACYCLIC_TEST_DATA_DIR) + "/bad/hrp2_plan.json";
  const std::string fifo = (tmp / "fifo.yaml").string();
  std::filesystem::remove(fifo);
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string errFile = (tmp / "stderr.txt").string();
  const std::string out = (tmp / "out.json").string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"plan " + problem + " -o " + out + " --time-limit nan", "--time-limit: expected a finite number in (0, 604800]"},
      {"plan " + problem + " -o " + out + " --time-limit 1e9", "--time-limit"},
      {"plan " + problem + " -o " + out + " --seed -5", "expected a seed: an integer in [0, 18446744073709551615]"},
      {"plan " + problem + " -o " + out + " --seed 99999999999999999999", "above 18446744073709551615"},
      {"plan " + problem + " -o " + out + " --threads 100000", "--threads"},
      {"verify " + problem + " " + plan + " --contact-tolerance nan", "--contact-tolerance: expected a finite number"},
      {"verify " + problem + " " + plan + " --normal-tolerance inf", "--normal-tolerance"},
      {"view " + problem + " " + plan + " -o " + dir + "/v.html --three /nonexistent.js",
       "/nonexistent.js: --three: three.js not found"},
      {"view " + problem + " " + plan + " -o /nonexistent/v.html",
       "cannot write: folder '/nonexistent' does not exist"},
      {"plan " + problem + " -o /nonexistent/plan.json", "/nonexistent/plan.json: -o: cannot write: folder"},
      {"plan " + problem + " -o /proc/version", "/proc/version: -o: cannot write in folder '/proc'"},
      {"plan " + problem + " -o " + dir, "-o: is a directory"},
      {"plan " + problem + " -o " + out + " --html /nonexistent/p.html", "--html: cannot write"},
      {"teleport", "unknown subcommand 'teleport' (expected one of: info, "},
      {"plan " + fifo, "fifo.yaml: is not a regular file"},
      {"info " + fifo, "fifo.yaml: is not a regular file"},
      {"verify " + problem + " " + fifo, "fifo.yaml: is not a regular file"},
      {"plan /dev/zero -o " + out, "/dev/zero: is not a regular file"},
      {"verify " + problem + " /dev/zero", "/dev/zero: is not a regular file"},
      {"rom " + fifo + " -o " + dir, "fifo.yaml: is not a regular file"},
      {"rom " + std::string(ACYCLIC_DATA_DIR) + "/robots/hrp2/hrp2.yaml --samples 100000000000 -o " + dir,
       "--samples: expected at most 10000000 samples, got 100000000000"},
  };
  for (const auto& [args, expected] : cases) {
    SCOPED_TRACE(args);
    std::filesystem::remove(out);
    const Output r = runIn(dir, "timeout 30 " + std::string(ACYCLIC_CLI_PATH) + " " + args, errFile, false);
    EXPECT_EQ(r.code, 2) << r.out << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_EQ(r.err.rfind("acyclic: error: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    EXPECT_EQ(r.out.find("states"), std::string::npos) << "planned before refusing: " << r.out;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
  std::filesystem::remove(fifo);
}
