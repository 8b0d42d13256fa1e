// The replaceable log handler (core/log.hpp): a host program receives the library's messages.
#include <gtest/gtest.h>

#include <thread>
#include <utility>
#include <vector>

#include "acyclic/core/log.hpp"

using namespace acyclic;

namespace {
/// Records every message it receives.
class Recorder : public LogHandler {
 public:
  void log(LogLevel level, const std::string& message) override { messages.emplace_back(level, message); }
  std::vector<std::pair<LogLevel, std::string>> messages;
};

}  // namespace

/// Restores the log level and the default handler after each test. Not in the anonymous
/// namespace: the TEST_F classes (external linkage) derive from it.
class LogHandlerTest : public ::testing::Test {
 protected:
  void SetUp() override { level_ = logLevel(); }
  void TearDown() override {
    setLogLevel(level_);
    setLogHandler(defaultLogHandler());
  }
  LogLevel level_ = LogLevel::Quiet;
};

TEST_F(LogHandlerTest, InstalledHandlerReceivesMessagesOfEnabledLevels) {
  auto rec = std::make_shared<Recorder>();
  const std::shared_ptr<LogHandler> previous = setLogHandler(rec);
  EXPECT_EQ(previous, defaultLogHandler());
  EXPECT_EQ(logHandler(), rec);
  setLogLevel(LogLevel::Info);
  ACYCLIC_WARN("w " << 1);
  ACYCLIC_INFO("i " << 2);
  ACYCLIC_DEBUG("d " << 3);  // above the level: not handed over
  ASSERT_EQ(rec->messages.size(), 2u);
  EXPECT_EQ(rec->messages[0].first, LogLevel::Warn);
  EXPECT_EQ(rec->messages[0].second, "w 1");
  EXPECT_EQ(rec->messages[1].first, LogLevel::Info);
  EXPECT_EQ(rec->messages[1].second, "i 2");
  setLogLevel(LogLevel::Quiet);
  ACYCLIC_WARN("quiet");
  EXPECT_EQ(rec->messages.size(), 2u);
}

TEST_F(LogHandlerTest, NullDropsAndScopedRestores) {
  auto outer = std::make_shared<Recorder>();
  setLogHandler(outer);
  setLogLevel(LogLevel::Debug);
  {
    auto inner = std::make_shared<Recorder>();
    ScopedLogHandler scoped(inner);
    ACYCLIC_INFO("inner");
    ASSERT_EQ(inner->messages.size(), 1u);
    EXPECT_EQ(inner->messages[0].second, "inner");
  }
  EXPECT_EQ(logHandler(), outer);
  ACYCLIC_INFO("outer");
  ASSERT_EQ(outer->messages.size(), 1u);
  setLogHandler(nullptr);
  EXPECT_EQ(logHandler(), nullptr);
  ACYCLIC_WARN("dropped");  // nowhere, no crash
  EXPECT_EQ(outer->messages.size(), 1u);
}

TEST_F(LogHandlerTest, CallbackHandlerMayLogItselfAndIsSerialisedAcrossThreads) {
  std::vector<std::string> got;
  bool inside = false, overlapped = false;
  setLogHandler(std::make_shared<CallbackLogHandler>([&](LogLevel, const std::string& m) {
    if (inside) overlapped = true;  // two threads in the handler at once
    inside = true;
    got.push_back(m);
    if (m == "first") ACYCLIC_INFO("nested");  // re-entrant: no deadlock
    inside = false;                            // (after the nested call: the outer call ends here too)
  }));
  setLogLevel(LogLevel::Info);
  ACYCLIC_INFO("first");
  ASSERT_EQ(got.size(), 2u);
  EXPECT_EQ(got[0], "first");
  EXPECT_EQ(got[1], "nested");
  got.clear();
  overlapped = false;  // the nested call above ran inside the outer one, on the same thread
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([t] {
      for (int i = 0; i < 200; ++i) ACYCLIC_INFO("t" << t);
    });
  for (auto& th : threads) th.join();
  EXPECT_EQ(got.size(), 800u);
  EXPECT_FALSE(overlapped);
}

TEST(LogLevelNames, AreTheDocumentedOnes) {
  EXPECT_STREQ(toString(LogLevel::Quiet), "quiet");
  EXPECT_STREQ(toString(LogLevel::Warn), "warn");
  EXPECT_STREQ(toString(LogLevel::Info), "info");
  EXPECT_STREQ(toString(LogLevel::Debug), "debug");
}
