#include "acyclic/core/progress.hpp"

#include <sys/ioctl.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>
#include <vector>

#include "acyclic/core/log.hpp"

namespace acyclic {

namespace {
using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// snprintf into a fixed buffer: drawing allocates nothing.
int formatInto(char* buf, std::size_t size, const char* stage, double fraction, double elapsed) {
  const double f = std::clamp(fraction, 0.0, 1.0);
  if (f >= 0.01 && f < 1.0) {
    const double eta = elapsed * (1.0 - f) / f;
    return std::snprintf(buf, size, "%s %3.0f%% %.1f s, ~%.1f s left", stage, std::floor(100.0 * f), elapsed, eta);
  }
  return std::snprintf(buf, size, "%s %3.0f%% %.1f s", stage, std::floor(100.0 * f), elapsed);
}
}  // namespace

// Every running stage, and the one terminal line drawing them.
struct ProgressBoard {
  std::mutex mutex;
  std::vector<ProgressStage*> active;
  std::FILE* out = nullptr;  // nullptr: stderr
  bool terminalOverride = false, overridden = false;
  std::atomic<long long> nextDraw{0};  // steady_clock ticks
  bool lineDrawn = false;
  char line[1024];

  std::FILE* stream() const { return out ? out : stderr; }
  bool terminal() const { return overridden ? terminalOverride : isatty(fileno(stderr)) != 0; }
  bool lineMode() const { return terminal() && logLevel() != LogLevel::Quiet; }
  int width() const {
    winsize ws{};
    if (!overridden && ioctl(fileno(stderr), TIOCGWINSZ, &ws) == 0 && ws.ws_col > 10)
      return std::min<int>(ws.ws_col, static_cast<int>(sizeof line) - 1);
    return 120;
  }
  // Caller holds the mutex.
  void draw() {
    const int w = width() - 1;
    int n = 0;
    for (ProgressStage* s : active) {
      const double e = s->elapsed();
      if (e < kProgressDelay) continue;
      s->shown_ = true;
      if (n > 0 && n + 3 < w) n += std::snprintf(line + n, sizeof line - static_cast<std::size_t>(n), " | ");
      if (n >= w) break;
      n += formatInto(line + n, sizeof line - static_cast<std::size_t>(n), s->name_.c_str(), s->fraction(), e);
      if (n >= w) break;
    }
    if (n == 0 && !lineDrawn) return;
    n = std::min(n, w);
    line[std::max(0, n)] = '\0';
    std::fprintf(stream(), "\r%s\033[K", line);
    std::fflush(stream());
    lineDrawn = n > 0;
  }
};

namespace {
ProgressBoard& board() {
  static ProgressBoard b;
  return b;
}
}  // namespace

std::string formatProgress(const std::string& stage, double fraction, double elapsedSeconds) {
  char buf[512];
  formatInto(buf, sizeof buf, stage.c_str(), fraction, elapsedSeconds);
  return buf;
}

void setProgressOutput(std::FILE* out, bool terminal) {
  ProgressBoard& b = board();
  std::lock_guard<std::mutex> lock(b.mutex);
  b.out = out;
  b.overridden = out != nullptr;
  b.terminalOverride = terminal;
  b.lineDrawn = false;
}

ProgressStage::ProgressStage(std::string name, double total)
    : name_(std::move(name)), total_(total > 0 ? total : 1.0), start_(Clock::now()) {
  ProgressBoard& b = board();
  std::lock_guard<std::mutex> lock(b.mutex);
  b.active.push_back(this);
  if (!b.lineMode() && logEnabled(LogLevel::Info)) {
    if (b.out) {
      std::fprintf(b.out, "acyclic: %s: start\n", name_.c_str());
    } else {
      logMessage(LogLevel::Info, name_ + ": start");
    }
  }
}

ProgressStage::~ProgressStage() { finish(); }

double ProgressStage::fraction() const { return std::clamp(done_.load(std::memory_order_relaxed) / total_, 0.0, 1.0); }
double ProgressStage::elapsed() const { return secondsSince(start_); }

void ProgressStage::update(double done) {
  done_.store(done, std::memory_order_relaxed);
  ProgressBoard& b = board();
  const long long now = Clock::now().time_since_epoch().count();
  if (now < b.nextDraw.load(std::memory_order_relaxed)) return;
  std::unique_lock<std::mutex> lock(b.mutex, std::try_to_lock);
  if (!lock.owns_lock()) return;
  b.nextDraw.store(now + std::chrono::duration_cast<Clock::duration>(std::chrono::milliseconds(100)).count(),
                   std::memory_order_relaxed);
  if (b.lineMode()) b.draw();
}

void ProgressStage::finish(bool ok) {
  ProgressBoard& b = board();
  std::lock_guard<std::mutex> lock(b.mutex);
  if (finished_) return;
  finished_ = true;
  b.active.erase(std::remove(b.active.begin(), b.active.end(), this), b.active.end());
  const double t = elapsed();
  char msg[600];
  std::snprintf(msg, sizeof msg, "%s: %s %.2f s", name_.c_str(), ok ? "done in" : "stopped after", t);
  if (b.lineMode()) {
    if (shown_) {
      std::fprintf(b.stream(), "\r%s\033[K\n", msg);
      b.lineDrawn = false;
      b.draw();
      std::fflush(b.stream());
    }
  } else if (logEnabled(LogLevel::Info)) {
    if (b.out) {
      std::fprintf(b.out, "acyclic: %s\n", msg);
    } else {
      logMessage(LogLevel::Info, msg);
    }
  }
}

}  // namespace acyclic
