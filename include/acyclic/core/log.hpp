#pragma once
/// @file
/// One quiet-by-default logging facade. The library never prints unless the level is
/// raised (the CLI's -v does that). Messages go to stderr, one line each.
#include <sstream>
#include <string>

namespace acyclic {

enum class LogLevel { Quiet = 0, Warn = 1, Info = 2, Debug = 3 };

void setLogLevel(LogLevel level);
LogLevel logLevel();
bool logEnabled(LogLevel level);
void logMessage(LogLevel level, const std::string& message);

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
