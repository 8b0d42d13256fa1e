#pragma once
/// @file
/// One quiet-by-default logging facade. The library never prints unless the level is
/// raised (the CLI's -v does that). Messages go to a replaceable handler (OMPL's OutputHandler
/// is the model: ompl::msg::useOutputHandler): by default StderrLogHandler, one line each on
/// stderr; a host program installs its own with setLogHandler (docs/planner.md, "Embedding").
#include <functional>
#include <memory>
#include <sstream>
#include <string>

namespace acyclic {

enum class LogLevel { Quiet = 0, Warn = 1, Info = 2, Debug = 3 };

/// "quiet", "warn", "info", "debug".
const char* toString(LogLevel level);

void setLogLevel(LogLevel level);
LogLevel logLevel();
/// True when messages of `level` reach the handler (level <= logLevel(), never for Quiet).
bool logEnabled(LogLevel level);
/// Hands one message (no trailing newline) to the installed handler, when logEnabled(level).
void logMessage(LogLevel level, const std::string& message);

/// Receives the library's log messages. Calls are serialised (one at a time, under the
/// library's log mutex), so a handler needs no locking of its own, but it may be called from
/// any thread that plans (solve with threads > 1, several planners at once). A handler may
/// log itself (the mutex is recursive), but must not wait for another thread that logs.
class LogHandler {
 public:
  virtual ~LogHandler() = default;
  /// One message of `level` (Warn, Info or Debug) without trailing newline.
  virtual void log(LogLevel level, const std::string& message) = 0;
};

/// The default handler: "acyclic: [warning: |debug: ]MESSAGE" on stderr, one line each.
class StderrLogHandler : public LogHandler {
 public:
  void log(LogLevel level, const std::string& message) override;
};

/// A handler calling a function (the Python binding's acyclic.set_log_handler uses it).
class CallbackLogHandler : public LogHandler {
 public:
  using Callback = std::function<void(LogLevel, const std::string&)>;
  explicit CallbackLogHandler(Callback callback) : callback_(std::move(callback)) {}
  void log(LogLevel level, const std::string& message) override;

 private:
  Callback callback_;
};

/// Installs `handler` for every later message and returns the previous one (keep it to
/// restore it). nullptr drops every message (OMPL's noOutputHandler). The library keeps a
/// reference, so the handler lives as long as it is installed.
std::shared_ptr<LogHandler> setLogHandler(std::shared_ptr<LogHandler> handler);
/// The installed handler (nullptr when messages are dropped).
std::shared_ptr<LogHandler> logHandler();
/// The stderr handler installed at start-up (restore it with setLogHandler(defaultLogHandler())).
std::shared_ptr<LogHandler> defaultLogHandler();

/// Installs a handler for its lifetime, then restores the previous one.
class ScopedLogHandler {
 public:
  explicit ScopedLogHandler(std::shared_ptr<LogHandler> handler) : previous_(setLogHandler(std::move(handler))) {}
  ~ScopedLogHandler() { setLogHandler(std::move(previous_)); }
  ScopedLogHandler(const ScopedLogHandler&) = delete;
  ScopedLogHandler& operator=(const ScopedLogHandler&) = delete;

 private:
  std::shared_ptr<LogHandler> previous_;
};

/// True when stderr is a terminal (progress bars are shown only then).
bool stderrIsTerminal();

/// Progress on a terminal for long work (sample databases, ROMs, benchmark campaigns).
/// Prints nothing when stderr is not a terminal or the log level is Quiet.
class Progress {
 public:
  Progress(std::string label, long total);
  ~Progress();
  void update(long done);
  void finish();

 private:
  std::string label_;
  long total_;
  int lastPercent_ = -1;
  bool active_;
};

}  // namespace acyclic

#define ACYCLIC_LOG(level, expr)                           \
  do {                                                     \
    if (::acyclic::logEnabled(level)) {                    \
      std::ostringstream acyclic_log_os_;                  \
      acyclic_log_os_ << expr;                             \
      ::acyclic::logMessage(level, acyclic_log_os_.str()); \
    }                                                      \
  } while (0)
#define ACYCLIC_WARN(expr) ACYCLIC_LOG(::acyclic::LogLevel::Warn, expr)
#define ACYCLIC_INFO(expr) ACYCLIC_LOG(::acyclic::LogLevel::Info, expr)
#define ACYCLIC_DEBUG(expr) ACYCLIC_LOG(::acyclic::LogLevel::Debug, expr)
