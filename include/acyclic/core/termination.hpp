#pragma once
/// @file
/// When long work must stop: a termination condition in the manner of OMPL's
/// PlannerTerminationCondition (a deadline and/or a callable, polled by the loops of every
/// phase), and the exception that set-up work (ROM and sample-database construction) throws
/// when it is stopped, so that nothing half-built is ever cached or returned as complete.
#include <chrono>
#include <functional>
#include <limits>

#include "acyclic/core/error.hpp"

namespace acyclic {

/// True once the work should stop: the deadline is passed or the callable says so. Cheap to
/// poll (one steady_clock read; the callable, when set, is called too); copyable, immutable.
/// The default-constructed condition never fires.
class TerminationCondition {
 public:
  using Clock = std::chrono::steady_clock;

  TerminationCondition() = default;
  /// Fires at `deadline`.
  explicit TerminationCondition(Clock::time_point deadline) : deadline_(deadline) {}
  /// Fires when `stop()` returns true (and at `deadline`, if given). `stop` must be callable
  /// from several threads at once.
  explicit TerminationCondition(std::function<bool()> stop, Clock::time_point deadline = Clock::time_point::max())
      : deadline_(deadline), stop_(std::move(stop)) {}
  /// Fires `seconds` after `start` (+inf or a non-finite value: never).
  static TerminationCondition after(double seconds, Clock::time_point start = Clock::now());

  bool operator()() const {
    return (deadline_ != Clock::time_point::max() && Clock::now() >= deadline_) || (stop_ && stop_());
  }
  /// Seconds left before the deadline (+inf without one, 0 once passed; the callable is not consulted).
  double remainingSeconds() const;
  Clock::time_point deadline() const { return deadline_; }
  /// Whether the condition can fire at all.
  bool active() const { return deadline_ != Clock::time_point::max() || stop_ != nullptr; }

 private:
  Clock::time_point deadline_ = Clock::time_point::max();
  std::function<bool()> stop_;
};

/// Thrown by work stopped by its TerminationCondition (set-up builds): an outcome, not bad
/// input; the planner turns it into the status time_limit.
class Interrupted : public Error {
 public:
  explicit Interrupted(const std::string& what) : Error(what) {}
};

}  // namespace acyclic
