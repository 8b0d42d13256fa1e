// P3 for P2: every transition P2 proposes planned once and remembered (transition_planner.hpp).
#include <algorithm>

#include "acyclic/core/log.hpp"

#include "acyclic/core/stopwatch.hpp"
#include "acyclic/motion/transition_planner.hpp"

namespace acyclic {

void appendTransition(Motion& motion, const TransitionSamples& samples, int from) {
  const int offset = motion.q.empty() ? 0 : static_cast<int>(motion.q.size()) - 1;
  TransitionMotion t;
  t.from = from;
  t.to = from + 1;
  t.begin = offset;
  t.planned = samples.planned;
  for (std::size_t i = motion.q.empty() ? 0 : 1; i < samples.q.size(); ++i) motion.q.push_back(samples.q[i]);
  t.end = static_cast<int>(motion.q.size()) - 1;
  for (MotionPhase phase : samples.phases) {
    phase.begin += offset;
    phase.end += offset;
    phase.contactsOf = phase.contactsOf == 0 ? t.from : t.to;
    t.phases.push_back(std::move(phase));
  }
  // The samples' phases cover every sample of the transition, its last one included; in the
  // motion that sample is owned by the next transition's first phase (or, for the last
  // transition, by the motion's rule for its final sample): phases cover [begin, end).
  if (!t.phases.empty()) t.phases.back().end = std::min(t.phases.back().end, t.end);
  motion.transitions.push_back(std::move(t));
}

struct MotionPlanner::Entry {
  VecX from, to;
  TransitionSamples samples;
};

MotionPlanner::MotionPlanner(const RobotDescription& description, const Scene& scene,
                             const MotionParameters& parameters, const AcceptanceParameters& acceptance,
                             const IkParameters& ik)
    : planner_(description, scene, parameters, acceptance, ik) {}
MotionPlanner::~MotionPlanner() = default;

const TransitionSamples* MotionPlanner::find(const State& from, const State& to) const {
  for (const Entry& e : cache_)
    if (e.from.size() == from.q.size() && e.to.size() == to.q.size() && e.from == from.q && e.to == to.q)
      return &e.samples;
  return nullptr;
}

bool MotionPlanner::check(const State& from, const State& to, std::string& why) {
  if (find(from, to)) return true;
  ScopedTimer timer(seconds_);
  ++planned_;
  Entry e{from.q, to.q, {}};
  if (!planner_.plan(from, to, e.samples)) {
    why = planner_.reason();
    ACYCLIC_DEBUG("motion: state " << to.broke << "/" << to.made << ": " << why);
    return false;
  }
  // Bounded: the candidates of one P2 run that passed; the accepted ones are among the last.
  constexpr std::size_t kMaxEntries = 4096;
  if (cache_.size() >= kMaxEntries) cache_.erase(cache_.begin());
  cache_.push_back(std::move(e));
  return true;
}

bool MotionPlanner::assemble(const std::vector<State>& states, Motion& motion, std::string& why) {
  motion = Motion();
  motion.dt = planner_.parameters().dt;
  if (states.empty()) return true;
  if (states.size() == 1) motion.q.push_back(states.front().q);
  for (std::size_t i = 0; i + 1 < states.size(); ++i) {
    if (!find(states[i], states[i + 1]) && !check(states[i], states[i + 1], why)) {
      why = "transition " + std::to_string(i) + " -> " + std::to_string(i + 1) + ": " + why;
      return false;
    }
    appendTransition(motion, *find(states[i], states[i + 1]), static_cast<int>(i));
  }
  return true;
}

}  // namespace acyclic
