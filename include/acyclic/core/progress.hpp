#pragma once
/// @file
/// Progress of long work (ROM and sample-database construction, set-up, benchmark and
/// calibration campaigns) on stderr:
/// - stderr a terminal and logging not Quiet: one updating line ("\r") showing every stage
///   running at the moment, each as `STAGE PERCENT% ELAPSED s, ~ETA s left`, shown once a
///   stage has run for `kProgressDelay` s (short work prints nothing); a shown stage ends with
///   one final line `STAGE: done in T s`;
/// - stderr not a terminal (piped) and log level Info (-v) or more: one log line when a stage
///   starts and one when it ends, with its time;
/// - otherwise nothing.
/// Stages may run on several threads at once (limbs built in parallel); update() is
/// thread-safe, allocation-free and cheap (the line is redrawn at most 10 times a second).
#include <atomic>
#include <chrono>
#include <cstdio>
#include <string>

namespace acyclic {

/// Seconds a stage runs before its line appears on a terminal.
constexpr double kProgressDelay = 1.0;

class ProgressStage {
 public:
  /// Starts stage `name` (e.g. "rom rarm") of `total` work units (> 0).
  ProgressStage(std::string name, double total);
  ~ProgressStage();
  ProgressStage(const ProgressStage&) = delete;
  ProgressStage& operator=(const ProgressStage&) = delete;

  /// Work done so far (clamped to [0, total]).
  void update(double done);
  /// Ends the stage (idempotent; the destructor calls it). `ok` false: the stage was stopped
  /// or failed ("stopped after T s").
  void finish(bool ok = true);

  const std::string& name() const { return name_; }
  double fraction() const;
  double elapsed() const;

 private:
  friend struct ProgressBoard;
  std::string name_;
  double total_;
  std::atomic<double> done_{0.0};
  std::chrono::steady_clock::time_point start_;
  bool finished_ = false;
  bool shown_ = false;  // drawn on the terminal line at least once (guarded by the board)
};

/// The text of one stage on the progress line: "rom rarm 42% 1.3 s, ~1.8 s left" (no ETA
/// before 1 % of the work or when done).
std::string formatProgress(const std::string& stage, double fraction, double elapsedSeconds);

/// Test hook: where progress goes and whether it counts as a terminal (default: stderr,
/// isatty(stderr)). Pass nullptr to restore the default.
void setProgressOutput(std::FILE* out, bool terminal);

}  // namespace acyclic
