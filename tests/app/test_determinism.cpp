// Determinism through the CLI: the default problem (data/problems/hrp2_stairs.yaml) planned
// 100 times with the same seed gives 100 identical plan files apart from the `timings` object,
// serially and with parallel attempts (--threads 2). Two runs are in flight at a time.
// Under a sanitizer build (10x slower) 10 runs of each are made.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr int kRuns = 10;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
constexpr int kRuns = 10;
#else
constexpr int kRuns = 100;
#endif
#else
constexpr int kRuns = 100;
#endif

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The plan text with the `timings` object removed; the text must be the planner's: `timings`
// is the last member, nothing else is dropped.
std::string withoutTimings(const std::string& text) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(text);
  EXPECT_TRUE(j.contains("timings"));
  EXPECT_EQ(j.back(), j["timings"]) << "timings is not the last member";
  j.erase("timings");
  return j.dump(1);
}

}  // namespace

TEST(Determinism, HundredRunsOfTheDefaultProblemGiveOnePlan) {
  const auto dir = std::filesystem::temp_directory_path() / "acyclic_test_determinism";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string problem = std::string(ACYCLIC_DATA_DIR) + "/problems/hrp2_stairs.yaml";
  std::string reference;
  for (int threads : {1, 2}) {
    for (int i = 0; i < kRuns; i += 2) {
      // Two runs at a time (the machine's two cores); each writes its own file.
      std::vector<std::unique_ptr<FILE, int (*)(FILE*)>> runs;
      std::vector<std::filesystem::path> files;
      for (int k = i; k < std::min(i + 2, kRuns); ++k) {
        files.push_back(dir / ("plan_" + std::to_string(threads) + "_" + std::to_string(k) + ".json"));
        const std::string cmd = std::string(ACYCLIC_CLI_PATH) + " plan " + problem + " --seed 0 --threads " +
                                std::to_string(threads) + " -o '" + files.back().string() + "' 2>&1";
        runs.emplace_back(popen(cmd.c_str(), "r"), pclose);
      }
      for (std::size_t k = 0; k < runs.size(); ++k) {
        std::string out;
        char buf[4096];
        while (std::fgets(buf, sizeof buf, runs[k].get())) out += buf;
        const int status = pclose(runs[k].release());
        ASSERT_EQ(WEXITSTATUS(status), 0) << out;
        const std::string text = slurp(files[k]);
        ASSERT_GT(text.size(), 1000u) << files[k];
        const std::string plan = withoutTimings(text);
        if (reference.empty()) reference = plan;
        ASSERT_EQ(plan, reference) << files[k] << " differs from " << files[0] << " (threads " << threads << ")";
        std::filesystem::remove(files[k]);
      }
    }
  }
  std::filesystem::remove_all(dir);
}
