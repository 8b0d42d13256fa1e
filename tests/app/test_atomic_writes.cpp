// Nothing half-written: every output of the CLI (plan, HTML viewer page, bench report, ROM
// meshes) goes through core's writeFileAtomic. A write failure is injected with a file-size
// limit (RLIMIT_FSIZE) on the CLI process: with SIGXFSZ ignored the write fails with EFBIG (the
// run reports it and exits 1), with SIGXFSZ at its default the process is killed in the middle
// of the write. Either way the previous output file must be intact and no other file (no
// truncated output, no temporary file) may be left in the folder.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

struct LimitedRun {
  bool signaled = false;
  int code = -1;  ///< exit code, or the signal number when signaled
  std::string output;
};

std::string readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Runs the CLI with `args` (stdout and stderr through a pipe, which the limit does not apply
// to), files limited to `maxBytes` bytes (0: no limit), SIGXFSZ ignored or not.
LimitedRun runLimited(const std::vector<std::string>& args, rlim_t maxBytes, bool ignoreXfsz) {
  int pipefd[2];
  if (::pipe(pipefd) != 0) return {};
  const pid_t pid = fork();
  if (pid == 0) {
    ::close(pipefd[0]);
    ::dup2(pipefd[1], 1);
    ::dup2(pipefd[1], 2);
    if (maxBytes > 0) {
      rlimit r{maxBytes, maxBytes};
      ::setrlimit(RLIMIT_FSIZE, &r);
    }
    std::signal(SIGXFSZ, ignoreXfsz ? SIG_IGN : SIG_DFL);
    std::vector<char*> argv;
    std::string cli = ACYCLIC_CLI_PATH;
    argv.push_back(cli.data());
    std::vector<std::string> copy = args;
    for (std::string& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(cli.c_str(), argv.data());
    ::_exit(127);
  }
  ::close(pipefd[1]);
  LimitedRun r;
  char buf[4096];
  for (ssize_t n; (n = ::read(pipefd[0], buf, sizeof buf)) != 0;) {
    if (n < 0) {
      if (errno == EINTR) continue;
      break;
    }
    r.output.append(buf, static_cast<std::size_t>(n));
  }
  ::close(pipefd[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  r.signaled = WIFSIGNALED(status);
  r.code = r.signaled ? WTERMSIG(status) : WEXITSTATUS(status);
  return r;
}

std::set<std::string> entries(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

}  // namespace

// Not in the anonymous namespace: the TEST_F classes (external linkage) derive from it.
class AtomicWrites : public ::testing::Test {
 protected:
  void SetUp() override {
    // One folder per test and process: ctest runs the tests of this fixture in parallel.
    root = fs::temp_directory_path() / ("acyclic_test_atomic_writes_" +
                                        std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) +
                                        "_" + std::to_string(::getpid()));
    fs::remove_all(root);
    out = root / "out";
    fs::create_directories(out);
  }
  void TearDown() override { fs::remove_all(root); }

  // `args` writes `file` (in out/, which holds only it): it is written once without a limit,
  // then rewritten with a 64-byte limit, failing and killed; the first version must survive.
  void expectIntact(const std::vector<std::string>& args, const std::string& file) {
    LimitedRun r = runLimited(args, 0, false);
    ASSERT_FALSE(r.signaled) << r.output;
    ASSERT_EQ(r.code, 0) << r.output;
    const std::string previous = readAll(out / file);
    ASSERT_GT(previous.size(), 64u) << "the output must be larger than the limit";
    const std::set<std::string> before = entries(out);

    r = runLimited(args, 64, true);  // the write fails: EFBIG
    EXPECT_FALSE(r.signaled);
    EXPECT_EQ(r.code, 1) << r.output;
    EXPECT_NE(r.output.find("cannot write: File too large"), std::string::npos) << r.output;
    EXPECT_EQ(readAll(out / file), previous) << file << " changed by a failed write";
    EXPECT_EQ(entries(out), before) << "a failed write left a file behind";

    r = runLimited(args, 64, false);  // killed by SIGXFSZ in the middle of the write
    EXPECT_TRUE(r.signaled) << r.output;
    EXPECT_EQ(r.code, SIGXFSZ);
    EXPECT_EQ(readAll(out / file), previous) << file << " changed by an interrupted write";
    EXPECT_EQ(entries(out), before) << "an interrupted write left a file behind";
  }

  fs::path root, out;
};

const std::string kStairsProblem = std::string(ACYCLIC_DATA_DIR) + "/problems/hrp2_stairs.yaml";
const std::string kHyqFlat = std::string(ACYCLIC_TEST_DATA_DIR) + "/planner/hyq_flat.yaml";

TEST_F(AtomicWrites, Plan) { expectIntact({"plan", kStairsProblem, "-o", (out / "plan.json").string()}, "plan.json"); }

TEST_F(AtomicWrites, ViewerPage) {
  const fs::path plan = root / "plan.json";
  ASSERT_EQ(runLimited({"plan", kStairsProblem, "-o", plan.string()}, 0, false).code, 0);
  expectIntact({"view", kStairsProblem, plan.string(), "-o", (out / "plan.html").string()}, "plan.html");
}

TEST_F(AtomicWrites, BenchReport) {
  expectIntact({"bench", kHyqFlat, "--runs", "1", "-o", (out / "bench.json").string()}, "bench.json");
}

TEST_F(AtomicWrites, RomMesh) {
  expectIntact({"rom", std::string(ACYCLIC_DATA_DIR) + "/robots/hyq/hyq.yaml", "--limb", "lf", "--samples", "500", "-o",
                out.string()},
               "lf.obj");
}
