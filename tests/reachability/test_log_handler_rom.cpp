// The library's own messages reach a host program's log handler (core/log.hpp): the ROM cache
// warns about a corrupt file and tells it rebuilds, through the installed handler, not stderr.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <vector>

#include "acyclic/core/files.hpp"
#include "acyclic/core/log.hpp"
#include "acyclic/reachability/rom_builder.hpp"

using namespace acyclic;

TEST(LogHandler, RomCacheMessagesGoToTheInstalledHandler) {
  const RobotDescription hyq = loadRobotDescription(ACYCLIC_DATA_DIR "/robots/hyq/hyq.yaml");
  const auto dir = std::filesystem::temp_directory_path() / ("acyclic_test_log_rom" + std::to_string(::getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  RomParameters p;
  p.samples = 500;
  p.seed = 9;
  writeFileAtomic(romCachePath(hyq, 1, p, dir.string()), "not an obj\n");

  std::vector<std::pair<LogLevel, std::string>> got;
  const LogLevel level = logLevel();
  setLogLevel(LogLevel::Info);
  {
    ScopedLogHandler scoped(
        std::make_shared<CallbackLogHandler>([&got](LogLevel l, const std::string& m) { got.emplace_back(l, m); }));
    (void)loadOrBuildRom(hyq, 1, p, dir.string());
  }
  setLogLevel(level);
  std::filesystem::remove_all(dir);
  // The corrupt cache file is reported through the handler (the build's progress goes to
  // core/progress.hpp, not to the log).
  ASSERT_GE(got.size(), 1u);
  EXPECT_EQ(got[0].first, LogLevel::Warn);
  EXPECT_NE(got[0].second.find("is unreadable, rebuilding"), std::string::npos) << got[0].second;
}
