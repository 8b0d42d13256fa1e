#include "acyclic/core/log.hpp"

#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <mutex>

namespace acyclic {
namespace {
std::atomic<int> g_level{static_cast<int>(LogLevel::Quiet)};
std::mutex g_mutex;  // stderr lines of Progress and of the default handler
// Serialises handler calls; recursive so that a handler may log (or swap handlers) itself.
std::recursive_mutex g_handlerMutex;
std::shared_ptr<LogHandler>& defaultHandlerSlot() {
  static std::shared_ptr<LogHandler> h = std::make_shared<StderrLogHandler>();
  return h;
}
std::shared_ptr<LogHandler>& handlerSlot() {
  static std::shared_ptr<LogHandler> h = defaultHandlerSlot();
  return h;
}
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

const char* toString(LogLevel level) {
  switch (level) {
    case LogLevel::Warn:
      return "warn";
    case LogLevel::Info:
      return "info";
    case LogLevel::Debug:
      return "debug";
    default:
      return "quiet";
  }
}

void logMessage(LogLevel level, const std::string& message) {
  if (!logEnabled(level)) return;
  std::lock_guard<std::recursive_mutex> lock(g_handlerMutex);
  // A copy: the handler stays alive through its call even if it replaces itself.
  const std::shared_ptr<LogHandler> handler = handlerSlot();
  if (handler) handler->log(level, message);
}

void StderrLogHandler::log(LogLevel level, const std::string& message) {
  std::lock_guard<std::mutex> lock(g_mutex);
  std::fprintf(stderr, "acyclic: %s%s\n", prefix(level), message.c_str());
}

void CallbackLogHandler::log(LogLevel level, const std::string& message) {
  if (callback_) callback_(level, message);
}

std::shared_ptr<LogHandler> setLogHandler(std::shared_ptr<LogHandler> handler) {
  std::lock_guard<std::recursive_mutex> lock(g_handlerMutex);
  std::shared_ptr<LogHandler> previous = std::move(handlerSlot());
  handlerSlot() = std::move(handler);
  return previous;
}

std::shared_ptr<LogHandler> logHandler() {
  std::lock_guard<std::recursive_mutex> lock(g_handlerMutex);
  return handlerSlot();
}

std::shared_ptr<LogHandler> defaultLogHandler() { return defaultHandlerSlot(); }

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
