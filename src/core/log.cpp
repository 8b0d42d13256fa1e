#include "acyclic/core/log.hpp"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <mutex>

namespace acyclic {
namespace {
std::atomic<int> g_level{static_cast<int>(LogLevel::Quiet)};
std::mutex g_mutex;
const char* prefix(LogLevel l) {
  switch (l) {
    case LogLevel::Warn:
      return "warning: ";
    case LogLevel::Info:
      return "";
    case LogLevel::Debug:
      return "debug: ";
    default:
      return "";
  }
}
}  // namespace

void setLogLevel(LogLevel level) { g_level = static_cast<int>(level); }
LogLevel logLevel() { return static_cast<LogLevel>(g_level.load()); }
bool logEnabled(LogLevel level) { return static_cast<int>(level) <= g_level.load() && level != LogLevel::Quiet; }

void logMessage(LogLevel level, const std::string& message) {
  std::lock_guard<std::mutex> lock(g_mutex);
  std::fprintf(stderr, "acyclic: %s%s\n", prefix(level), message.c_str());
}

bool stderrIsTerminal() { return isatty(fileno(stderr)) != 0; }

Progress::Progress(std::string label, long total)
    : label_(std::move(label)),
      total_(total > 0 ? total : 1),
      active_(stderrIsTerminal() && logLevel() != LogLevel::Quiet) {}

Progress::~Progress() { finish(); }

void Progress::update(long done) {
  if (!active_) return;
  const int pct = static_cast<int>(100.0 * static_cast<double>(done) / static_cast<double>(total_));
  if (pct == lastPercent_) return;
  lastPercent_ = pct;
  std::lock_guard<std::mutex> lock(g_mutex);
  std::fprintf(stderr, "\r%s: %3d%%", label_.c_str(), pct);
  std::fflush(stderr);
}

void Progress::finish() {
  if (!active_) return;
  active_ = false;
  std::lock_guard<std::mutex> lock(g_mutex);
  std::fprintf(stderr, "\r%s: done\n", label_.c_str());
}

}  // namespace acyclic
