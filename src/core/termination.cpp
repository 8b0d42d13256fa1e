#include "acyclic/core/termination.hpp"

#include <cmath>

namespace acyclic {

TerminationCondition TerminationCondition::after(double seconds, Clock::time_point start) {
  if (!std::isfinite(seconds)) return TerminationCondition();
  const double s = std::max(0.0, seconds);
  // Beyond ~100 years: no deadline (avoids overflowing the clock's representation).
  if (s > 3.0e9) return TerminationCondition();
  return TerminationCondition(start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s)));
}

double TerminationCondition::remainingSeconds() const {
  if (deadline_ == Clock::time_point::max()) return std::numeric_limits<double>::infinity();
  return std::max(0.0, std::chrono::duration<double>(deadline_ - Clock::now()).count());
}

}  // namespace acyclic
