// Progress of long work (core/progress.hpp): the line's text, terminal mode (shown after the
// delay, one final line per shown stage), piped mode with -v (start and end lines), quiet.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <thread>

#include "acyclic/core/log.hpp"
#include "acyclic/core/progress.hpp"
#include "acyclic/core/termination.hpp"

using namespace acyclic;

namespace {
std::string captured(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string s;
  char buf[512];
  while (std::fgets(buf, sizeof buf, f)) s += buf;
  return s;
}
}  // namespace

TEST(Progress, LineText) {
  EXPECT_EQ(formatProgress("rom rarm", 0.42, 1.3), "rom rarm  42% 1.3 s, ~1.8 s left");
  EXPECT_EQ(formatProgress("samples lf", 0.0, 2.0), "samples lf   0% 2.0 s");
  EXPECT_EQ(formatProgress("samples lf", 1.0, 2.0), "samples lf 100% 2.0 s");
}

TEST(Progress, TerminalShowsLongStagesOnlyAndEndsThemWithOneLine) {
  const LogLevel before = logLevel();
  setLogLevel(LogLevel::Warn);
  std::FILE* f = std::tmpfile();
  ASSERT_TRUE(f);
  setProgressOutput(f, true);
  {
    ProgressStage quick("quick stage", 10);
    quick.update(10);
  }
  EXPECT_EQ(captured(f), "");  // under kProgressDelay: nothing at all
  {
    ProgressStage slow("slow stage", 100);
    std::this_thread::sleep_for(std::chrono::milliseconds(static_cast<int>(1000 * kProgressDelay) + 150));
    slow.update(50);
  }
  const std::string out = captured(f);
  EXPECT_NE(out.find("\rslow stage  50% "), std::string::npos) << out;
  EXPECT_NE(out.find("s left"), std::string::npos) << out;
  EXPECT_NE(out.find("slow stage: done in "), std::string::npos) << out;
  EXPECT_EQ(out.find("quick"), std::string::npos) << out;
  setProgressOutput(nullptr, false);
  std::fclose(f);
  setLogLevel(before);
}

TEST(Progress, PipedLogsStartAndEndWithVerboseOnly) {
  const LogLevel before = logLevel();
  std::FILE* f = std::tmpfile();
  ASSERT_TRUE(f);
  setProgressOutput(f, false);
  setLogLevel(LogLevel::Warn);
  { ProgressStage s("quiet stage", 5); }
  EXPECT_EQ(captured(f), "");
  setLogLevel(LogLevel::Info);
  {
    ProgressStage s("verbose stage", 5);
    s.update(5);
  }
  {
    ProgressStage s("stopped stage", 5);
    s.finish(false);
  }
  const std::string out = captured(f);
  EXPECT_NE(out.find("acyclic: verbose stage: start\nacyclic: verbose stage: done in "), std::string::npos) << out;
  EXPECT_NE(out.find("acyclic: stopped stage: stopped after "), std::string::npos) << out;
  EXPECT_EQ(out.find('\r'), std::string::npos) << out;
  setProgressOutput(nullptr, false);
  std::fclose(f);
  setLogLevel(before);
}

TEST(TerminationCondition, DeadlineAndCallable) {
  EXPECT_FALSE(TerminationCondition()());
  EXPECT_FALSE(TerminationCondition().active());
  EXPECT_TRUE(std::isinf(TerminationCondition().remainingSeconds()));
  EXPECT_TRUE(TerminationCondition::after(0.0)());
  EXPECT_FALSE(TerminationCondition::after(100.0)());
  EXPECT_GT(TerminationCondition::after(100.0).remainingSeconds(), 99.0);
  EXPECT_FALSE(TerminationCondition::after(std::numeric_limits<double>::infinity()).active());
  bool flag = false;
  const TerminationCondition c([&flag]() { return flag; });
  EXPECT_FALSE(c());
  flag = true;
  EXPECT_TRUE(c());
}
